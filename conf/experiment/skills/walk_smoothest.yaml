# @package _global_
# Skill recipe: skills/walk_smoother (policy:walk with the action-rate penalty at -0.2: 0.68 m/s
# straight, 0.40-0.45 toward random goals, leg |da| 0.13 and 5.5 % saturated, against the shipped
# walk's 0.15 and 7.7 %) trained on with the penalty at -0.5: the way down to the 0.10 reference.
# Target (issue 12): leg |da| <= 0.10 and <= 14 % saturated, >= 0.6 m/s straight, >= 0.4 m/s
# toward random goals, fell <= 1/10.
experiment:
  name: skills/walk_smoothest
  parent: skills/walk_smoother
  init_from_parent: true
  change: "from walk_smoother's result: action_rate -0.2 -> -0.5, 1.5 M frames"
  note: ""
  claim: ""
  changes: [init_from, task.rewards.action_rate.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  critic_warmup: 0
frames: 1_500_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.3
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -60.0}
    action_rate: {weight: -0.5}
  terminations:
    goal_reached: {time_out: true}
