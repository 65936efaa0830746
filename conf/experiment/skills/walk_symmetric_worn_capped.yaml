# @package _global_
# Skill recipe: policy:walk (walk_symmetric_steady) fine-tuned on worn servos (randomization=
# worn_servos) with the speed its reward pays for capped lower, 0.7 -> 0.6 m/s. On tired servos
# (physics=strict_servo) policy:walk falls forward as it speeds up, and training across the servo
# range at the same cap did not stop it (walk_symmetric_worn: 8/10): the gait must keep torque in
# reserve at its top speed, so the top speed it is paid for comes down.
# Target (issue 12): strict_servo >= 80 % of the speeds, at most one extra fall in 10, the
# training-physics walk >= 0.6 / 0.4 m/s.
defaults:
  - override /randomization: worn_servos
  - _self_

experiment:
  name: skills/walk_symmetric_worn_capped
  parent: skills/walk_symmetric_steady
  init_from_parent: true
  change: "from walk_symmetric_steady's result: randomization=worn_servos and velocity_forward.max_speed 0.7 -> 0.6, 3 M frames"
  note: ""
  claim: ""
  changes: [randomization, task.rewards.velocity_forward.max_speed, frames]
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
    fall: {weight: -120.0}
    action_rate: {weight: -0.5}
  terminations:
    goal_reached: {time_out: true}
