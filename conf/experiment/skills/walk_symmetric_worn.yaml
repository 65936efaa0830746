# @package _global_
# Skill recipe: policy:walk (walk_symmetric_steady) fine-tuned on worn servos (randomization=
# worn_servos: gain, stall torque and no-load speed drawn apart, and the gears' dry friction
# 1-2.2x). walk_symmetric_servos drew the first three and still fell 8/10 on physics=strict_servo;
# the doubled friction loss, which it never drew, beside the weaker drive fells policy:walk 4/10.
# Target (issue 12): strict_servo >= 80 % of the speeds, at most one extra fall in 10, the
# training-physics walk >= 0.6 / 0.4 m/s.
defaults:
  - override /randomization: worn_servos
  - _self_

experiment:
  name: skills/walk_symmetric_worn
  parent: skills/walk_symmetric_steady
  init_from_parent: true
  change: "from walk_symmetric_steady's result: randomization=worn_servos (servos plus friction loss 1-2.2x), 2 M frames"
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
