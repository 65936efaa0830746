# @package _global_
# Skill recipe: skills/walk_symmetric_worn_capped (policy:walk on worn servos, its speed paid up to
# 0.6 m/s: on tired servos, physics=strict_servo, it fell 4/10 straight where policy:walk falls
# 10/10, at 0.475 of its 0.651 m/s) trained on with falls costing more, -120 -> -200.
# Target (issue 12): strict_servo >= 80 % of the speeds, at most one extra fall in 10, the
# training-physics walk >= 0.6 / 0.4 m/s.
defaults:
  - override /randomization: worn_servos
  - _self_

experiment:
  name: skills/walk_symmetric_worn_capped_steady
  parent: skills/walk_symmetric_worn_capped
  init_from_parent: true
  change: "from walk_symmetric_worn_capped's result: fall -120 -> -200"
  note: ""
  claim: ""
  changes: [task.rewards.fall.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  symmetry_coef: 1.0
frames: 3_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.2
  rewards:
    velocity_forward: {max_speed: 0.6}
    fall: {weight: -200.0}
    action_rate: {weight: -0.5}
  terminations:
    goal_reached: {time_out: true}
