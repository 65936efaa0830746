# The thesis's Isaac Gym drive (reference isaacgym_cfg, bez_model_facts.md section 5), for
# comparing with the thesis on its own terms: every joint a PD drive, kp 100 N m/rad, kd 7.5
# N m s/rad, the total clamped at the effort limit 2.5 N m (also on arms and head), DOF friction
# 0.1, armature 0.001, no torque-speed line (no back-EMF). Use it with sim=thesis (60 Hz policy;
# its 1/480 s physics step keeps the clamped kd from chattering: see docs/physics.md).
# Not represented: Isaac's 2 pi rad/s joint velocity limit (MuJoCo has no velocity clamp);
# bezlab-eval's smoothness figures and docs/physics.md show what speeds a policy uses.
defaults:
  - bez
  - _self_
fix_com_slips: false   # the URDF's calve/ankle COMs as Isaac Gym read them
servo:
  legs: {model: ideal_pd, kp: 100.0, kd: 7.5, damping: 0.0, armature: 0.001, frictionloss: 0.1,
         torque_scale: 1.0, speed_scale: 1.0}
  arms: {model: ideal_pd, kp: 100.0, kd: 7.5, damping: 0.0, armature: 0.001, frictionloss: 0.1,
         torque_scale: 1.0, speed_scale: 1.0}
  head: {model: ideal_pd, kp: 100.0, kd: 7.5, damping: 0.0, armature: 0.001, frictionloss: 0.1,
         torque_scale: 1.0, speed_scale: 1.0}
