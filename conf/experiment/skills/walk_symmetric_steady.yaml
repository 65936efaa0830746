# @package _global_
# Skill recipe: skills/walk_symmetric_arrive trained on as the shipped walk's chain went from
# walk_arrive to walk_smoothest_steady, in one stage: the action rate paid for (-0.01 -> -0.5:
# leg |da| to the 0.10 reference), falls dearer (-30 -> -120) and most goals random (a share of
# 0.2 straight), the symmetry loss kept.
# Target (issue 12): >= 0.6 m/s straight, >= 0.4 m/s toward random goals, fell <= 1/10, leg |da|
# <= 0.10 and <= 14 % saturated; held out >= 80 % of every speed and at most one extra fall in 10.
experiment:
  name: skills/walk_symmetric_steady
  parent: skills/walk_symmetric_arrive
  init_from_parent: true
  change: "from walk_symmetric_arrive's result: action_rate -0.5, fall -120, straight share 0.5 -> 0.2, 2 M frames"
  note: ""
  claim: ""
  changes: [frames, task.params.fixed_share, task.rewards.action_rate.weight, task.rewards.fall.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  symmetry_coef: 1.0
frames: 2_000_000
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
