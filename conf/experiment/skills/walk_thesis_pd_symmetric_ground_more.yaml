# @package _global_
# Skill recipe: skills/walk_thesis_pd_symmetric_ground's result trained 1.5 M frames more on the
# same randomised ground (floor friction 0.45-1.1x, contact time 0.8-3x): after its first 1.5 M
# the soft-ground straight falls went from 10/10 to 6/10 (measured without the randomisation).
# Target (issue 12): held out >= 80 % of every speed and at most one extra fall in 10, the
# training-physics walk >= 1.0 / 0.55 m/s.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_ground_more
  parent: skills/walk_thesis_pd_symmetric_ground
  init_from_parent: true
  change: "from walk_thesis_pd_symmetric_ground's result: 1.5 M frames more on the randomised ground"
  note: ""
  claim: ""
  changes: []
init_from: null  # the parent's result (init_from_parent)
algo:
  symmetry_coef: 1.0
  gamma: 0.98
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
