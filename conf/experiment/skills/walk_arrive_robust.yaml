# @package _global_
# Skill recipe: skills/walk_arrive_steady (shipped as policy:walk: 0.66 m/s straight, 0.40-0.48
# toward random goals, no fall in 150 random-goal attempts, but held out its straight walk fell
# 10/10 on tired servos, physics=strict_servo, and 10/10 on soft contacts) trained on with the
# ground and the servos randomised (randomization=ground_and_servos: friction 0.45-1.1, contact
# time constants 0.8-3x, stall torque and no-load speed 0.75-1.05; the held-out profiles lie inside).
# Target (issue 12, item 4): >= 80 % of every speed and at most one extra fall in 10 held out,
# the training-physics targets kept.
defaults:
  - override /randomization: ground_and_servos
  - _self_

experiment:
  name: skills/walk_arrive_robust
  parent: skills/walk_arrive_steady
  init_from_parent: true
  change: "from walk_arrive_steady's result: randomization=ground_and_servos, 2 M frames"
  note: ""
  claim: ""
  changes: [randomization]
init_from: null  # the parent's result (init_from_parent)
algo:
  critic_warmup: 0
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.3
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -60.0}
  terminations:
    goal_reached: {time_out: true}
