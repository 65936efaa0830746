# @package _global_
# Skill recipe: skills/walk_symmetric_tired_worn_ground's result (no more than one fall in 10 on
# any held-out profile, but 0.38-0.39 m/s toward random goals and 78 % of its straight speed on
# tired servos) with its speed paid half as much again (velocity_forward weight 2 -> 3).
# Target (issue 12): every held-out profile >= 80 % of the speeds, at most one extra fall in 10,
# the training-physics walk >= 0.6 / 0.4 m/s, fell <= 1/10.
defaults:
  - override /randomization: tired_worn_ground
  - _self_

experiment:
  name: skills/walk_symmetric_tired_worn_ground_fast
  parent: skills/walk_symmetric_tired_worn_ground
  init_from_parent: true
  change: "from walk_symmetric_tired_worn_ground's result: velocity_forward weight 2 -> 3, 1.5 M frames"
  note: ""
  claim: ""
  changes: [frames, init_from, task.rewards.velocity_forward.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  symmetry_coef: 1.0
frames: 1_500_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.2
  rewards:
    velocity_forward: {weight: 3.0, max_speed: 0.7}
    fall: {weight: -120.0}
    action_rate: {weight: -0.5}
  terminations:
    goal_reached: {time_out: true}
