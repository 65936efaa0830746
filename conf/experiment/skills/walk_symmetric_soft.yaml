# @package _global_
# Skill recipe: policy:walk (walk_symmetric_steady) fine-tuned on soft ground only
# (randomization=soft_ground: contact time constants 1-3x). On physics=soft_contacts it keeps 79 %
# of its straight speed on seed 7 (0.617 of 0.779 m/s) and falls 2/10 toward random goals (0 on the
# nominal floor): one point and one fall over issue 12's held-out target.
# Target (issue 12): soft_contacts >= 80 % of the speeds, at most one extra fall in 10, the
# training-physics walk >= 0.6 / 0.4 m/s; physics=soft_contacts lies inside the range.
defaults:
  - override /randomization: soft_ground
  - _self_

experiment:
  name: skills/walk_symmetric_soft
  parent: skills/walk_symmetric_steady
  init_from_parent: true
  change: "from walk_symmetric_steady's result (policy:walk): randomization=soft_ground, 2 M frames"
  note: ""
  claim: ""
  changes: [randomization]
init_from: null  # the parent's result (init_from_parent)
algo:
  symmetry_coef: 1.0
frames: 2_000_000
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
