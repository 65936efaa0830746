# @package _global_
# Skill recipe: skills/walk_smoothest_steady (leg |da| 0.100, 8 % saturated, 0.62 m/s straight,
# 0.39-0.44 toward random goals, no turning fall in 60) trained on with the same rewards for 1.5 M
# frames more: its fall penalty had just doubled; does the random-goal walk win back its speed?
# Target (issue 12): leg |da| <= 0.10 and <= 14 % saturated, >= 0.6 m/s straight, >= 0.4 m/s
# toward random goals, fell <= 1/10.
experiment:
  name: skills/walk_smoothest_steady_more
  parent: skills/walk_smoothest_steady
  init_from_parent: true
  change: "walk_smoothest_steady once more, from its own result, 1.5 M frames"
  note: ""
  claim: ""
  changes: []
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
