# @package _global_
# Skill recipe: skills/walk_thesis_pd_symmetric_ground_more's result (3 M frames on randomised
# ground: soft ground still 7/10 straight falls, with the fall costing 30 against a velocity weight
# of 4) trained on with the fall four times dearer (-120, as policy:walk_sturdy's recipe).
# Target (issue 12): held out >= 80 % of every speed and at most one extra fall in 10, the
# training-physics walk >= 1.0 / 0.55 m/s.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_ground_careful
  parent: skills/walk_thesis_pd_symmetric_ground_more
  init_from_parent: true
  change: "from walk_thesis_pd_symmetric_ground_more's result: fall weight -30 -> -120, 2 M frames"
  note: ""
  claim: ""
  changes: [frames, task.rewards.fall.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  symmetry_coef: 1.0
  gamma: 0.98
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -120.0}
  terminations:
    goal_reached: {time_out: true}
