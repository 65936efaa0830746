# The thesis's timing (reference isaacgym_cfg: dt 1/60 s, controlFrequencyInv 1): a 60 Hz policy.
# Isaac stepped PhysX at 1/120 s, whose PD drive is implicit with the force clamped; MuJoCo's
# clamped position actuator integrates kd 7.5 explicitly, which chatters at 1/120 s (Bez falls
# at zero action) and holds still from 1/480 s: 8 physics steps per control step.
defaults:
  - default
  - _self_
control_hz: 60
substeps: 8
