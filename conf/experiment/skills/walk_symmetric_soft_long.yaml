# @package _global_
# Skill recipe: skills/walk_symmetric_soft (policy:walk on soft ground only, 2 M frames: worse on
# the soft ground it trained on, 6/10 falls against policy:walk's 0/10) trained 5 M frames instead,
# to tell a fine-tune that had not got there yet from one that moves away.
# Target (issue 12): soft_contacts >= 80 % of the speeds, at most one extra fall in 10, the
# training-physics walk >= 0.6 / 0.4 m/s; physics=soft_contacts lies inside the range.
defaults:
  - override /randomization: soft_ground
  - _self_

experiment:
  name: skills/walk_symmetric_soft_long
  parent: skills/walk_symmetric_soft
  init_from_parent: false
  change: "from policy:walk as walk_symmetric_soft: 5 M frames instead of 2 M"
  note: ""
  claim: ""
  changes: [frames, init_from]
init_from: policy:walk  # walk_symmetric_steady's result
algo:
  symmetry_coef: 1.0
frames: 5_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.2
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -120.0}
    action_rate: {weight: -0.5}
  terminations:
    goal_reached: {time_out: true}
