# @package _global_
# Skill recipe: skills/walk_thesis_pd_symmetric_narrow in 1 M frames instead of 1.5 M, from
# walk_thesis_pd_quick_short: the end of the 8 M-frame chain
# (`bezlab-train -m +experiment/skills=walk_thesis_pd_quick_narrow` trains all four stages).
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10, leg
# <= 14 % saturated.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_quick_narrow
  parent: skills/walk_thesis_pd_quick_short
  init_from_parent: true
  change: "from walk_thesis_pd_quick_short's result: the policy's std reset to 0.12 (walk_thesis_pd_symmetric_narrow: 1.5 M frames)"
  note: ""
  claim: ""
  changes: [algo.init_from_std]
init_from: null  # the parent's result (init_from_parent)
algo:
  symmetry_coef: 1.0
  gamma: 0.98
  init_from_std: 0.12
frames: 1_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
