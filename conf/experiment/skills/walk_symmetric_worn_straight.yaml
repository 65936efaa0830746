# @package _global_
# Skill recipe: skills/walk_symmetric_worn (policy:walk over worn servos) trained on with half
# the goals straight ahead (a fifth before). On tired servos (physics=strict_servo) it fell in
# 8/10 straight attempts but 1/10 toward random goals, the falls coming as the straight walk
# speeds up: the straight walk is where the servos' reserve runs out, and the rarer case in
# training. Target (issue 12): strict_servo >= 80 % of the speeds, at most one extra fall in 10,
# the training-physics walk >= 0.6 / 0.4 m/s.
defaults:
  - override /randomization: worn_servos
  - _self_

experiment:
  name: skills/walk_symmetric_worn_straight
  parent: skills/walk_symmetric_worn
  init_from_parent: true
  change: "from walk_symmetric_worn's result: half the goals straight (fixed_share 0.2 -> 0.5), 2 M frames"
  note: ""
  claim: ""
  changes: [task.params.fixed_share]
init_from: null  # the parent's result (init_from_parent)
algo:
  symmetry_coef: 1.0
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -120.0}
    action_rate: {weight: -0.5}
  terminations:
    goal_reached: {time_out: true}
