# @package _global_
# Skill recipe: skills/walk_smoothest (leg |da| 0.10, 8.5 % saturated, 0.64 m/s straight, but
# 0.34-0.43 m/s toward random goals with 7 turning falls in 60) trained on with a fall costing twice
# as much and more turning practice, as skills/walk_arrive_steady stopped the turning falls of
# skills/walk_arrive (fall -30 -> -60, random goals 50 -> 70 %).
# Target (issue 12): leg |da| <= 0.10 and <= 14 % saturated, >= 0.6 m/s straight, >= 0.4 m/s
# toward random goals, fell <= 1/10.
experiment:
  name: skills/walk_smoothest_steady
  parent: skills/walk_smoothest
  init_from_parent: true
  change: "from walk_smoothest's result: fall -60 -> -120, random-goal share 0.7 -> 0.8, 1.5 M frames"
  note: ""
  claim: ""
  changes: [task.params.fixed_share, task.rewards.fall.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  critic_warmup: 0
frames: 1_500_000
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
