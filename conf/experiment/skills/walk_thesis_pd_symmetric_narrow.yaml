# @package _global_
# Skill recipe: skills/walk_thesis_pd_symmetric_short (the symmetric thesis-physics walk at gamma
# 0.98) with the policy's std reset to 0.12, the change that moved policy:walk_thesis_pd's chain
# closer to 1.0 m/s (skills/walk_thesis_pd_clearance_narrow): bezlab-eval measures the policy's
# mean, and a narrower policy trains on gaits closer to it.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10, leg
# <= 14 % saturated.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_narrow
  parent: skills/walk_thesis_pd_symmetric_short
  init_from_parent: true
  change: "from walk_thesis_pd_symmetric_short's result: the policy's std reset to 0.12, 1.5 M frames"
  note: ""
  claim: ""
  changes: [algo.init_from_std]
init_from: null  # the parent's result (init_from_parent)
algo:
  symmetry_coef: 1.0
  gamma: 0.98
  init_from_std: 0.12
frames: 1_500_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
