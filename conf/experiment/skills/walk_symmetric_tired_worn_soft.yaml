# @package _global_
# Skill recipe: skills/walk_symmetric_tired_worn (policy:walk fine-tuned on tired, worn servos) on
# soft ground as well (randomization=tired_worn_soft): the held-out strict_servo and soft_contacts
# profiles both inside its draws. Evaluated with the randomisation off (bezlab-eval's default).
# Target (issue 12): strict_servo, low_friction and soft_contacts >= 80 % of the speeds, at most
# one extra fall in 10, the training-physics walk >= 0.6 / 0.4 m/s.
defaults:
  - override /randomization: tired_worn_soft
  - _self_

experiment:
  name: skills/walk_symmetric_tired_worn_soft
  parent: skills/walk_symmetric_tired_worn
  init_from_parent: false
  change: "walk_symmetric_tired_worn on soft ground too: randomization=tired_worn_soft, 4 M frames"
  note: ""
  claim: ""
  changes: [frames, randomization]
init_from: policy:walk  # walk_symmetric_steady's result
algo:
  symmetry_coef: 1.0
frames: 4_000_000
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
