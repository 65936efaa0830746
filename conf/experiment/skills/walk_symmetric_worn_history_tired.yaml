# @package _global_
# Skill recipe: skills/walk_symmetric_worn_history (policy:walk reading its servos' recent errors,
# trained on worn servos) trained on where the servos tire together (randomization=
# tired_worn_servos): worn_servos drew gain, torque, speed and friction apart and so almost never
# the corner physics=strict_servo sits in, where it still fell 7/10.
# Target (issue 12): strict_servo >= 80 % of the speeds, at most one extra fall in 10, the
# training-physics walk >= 0.6 / 0.4 m/s.
defaults:
  - override /randomization: tired_worn_servos
  - _self_

experiment:
  name: skills/walk_symmetric_worn_history_tired
  parent: skills/walk_symmetric_worn_history
  init_from_parent: true
  change: "from walk_symmetric_worn_history's result: randomization=tired_worn_servos (the servos tire together)"
  note: ""
  claim: ""
  changes: [init_from, randomization]
init_from: null  # the parent's result (init_from_parent)
algo:
  symmetry_coef: 1.0
frames: 3_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.2
  observations:
    servo_error_history: {steps: 3, scale: 0.05}
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -120.0}
    action_rate: {weight: -0.5}
  terminations:
    goal_reached: {time_out: true}
