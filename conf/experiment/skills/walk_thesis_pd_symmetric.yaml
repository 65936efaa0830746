# @package _global_
# Skill recipe: skills/walk_thesis_pd_clearance_short (shipped as policy:walk_thesis_pd: 1.0 m/s
# straight, 18 % of leg actions at their bound) trained on with the mirror-symmetry loss
# (algo.symmetry_coef, bezlab.objectives.symmetry). Its saturation is a lopsided posture (left hip
# roll at +bound on 58 % of steps, left ankle roll at -bound on 75 %, right hip yaw at -bound on 48 %:
# experiments/results/saturation_by_joint.py), and its mean action in the mirrored state differs
# from the mirrored mean action by 1.06 (mean square over the 16 moving joints, actions in [-1, 1];
# hip yaws 2.40; experiments/results/symmetry_gap.py, straight goal, seed 7): one leg holds a
# bound the other does not. Asking both legs for one gait asks it to
# leave that posture.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10, leg
# actions no rougher than the main job's walk (<= 14 % saturated).
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric
  parent: skills/walk_thesis_pd_clearance_short
  init_from_parent: true
  change: "from walk_thesis_pd_clearance_short's result: symmetry loss 1.0, 2 M frames"
  note: ""
  claim: ""
  changes: [algo.symmetry_coef, frames]
init_from: null  # the parent's result (init_from_parent)
algo:
  init_from_std: 0.12
  gamma: 0.98
  symmetry_coef: 1.0
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -30.0}
    foot_clearance: {weight: 1.0, height: 0.03}
    action_l2: {weight: -0.1}
  terminations:
    goal_reached: {time_out: true}
