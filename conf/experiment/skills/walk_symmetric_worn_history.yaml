# @package _global_
# Skill recipe: skills/walk_symmetric_worn (policy:walk fine-tuned on worn servos) with the
# servos' recent position errors in the observation (servo_error_history: target - joint
# position over the last 3 control steps). Without them the policy cannot tell tired servos from
# fresh ones and walks cautiously on all of them (walk_symmetric_worn: 15 % slower nominally) or
# falls on the tired ones (policy:walk: strict_servo fell 10/10). policy:walk's networks are
# widened for the new inputs at zero weight, so the run starts from its walk exactly.
# Target (issue 12): strict_servo >= 80 % of the speeds, at most one extra fall in 10, the
# training-physics walk >= 0.6 / 0.4 m/s.
defaults:
  - override /randomization: worn_servos
  - _self_

experiment:
  name: skills/walk_symmetric_worn_history
  parent: skills/walk_symmetric_worn
  init_from_parent: false
  change: "from policy:walk as walk_symmetric_worn, the servo error history observed, 3 M frames"
  note: ""
  claim: ""
  changes: [frames, init_from, task.observations.servo_error_history]
init_from: policy:walk  # walk_symmetric_steady's result, widened for the new observation term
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
