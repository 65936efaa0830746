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
  note: "1.5 M frames, 5.7 min alone (AMD EPYC, 2 vCPU), from walk_smoother's run (init_from=its checkpoint): eval seed 1000 0.640 m/s straight, 0.409 toward random goals, fell 0/10 and 0/10; seed 7 0.644 / 0.340, fell 0 and 2; seed 2 (40) 0.640 / 0.429, fell 0/40 and 5/40; leg |da| 0.097-0.098, 8.4-8.5 % saturated: the first default-servo walk within issue 12's smoothness reference (0.10, 14 %), straight still over 0.6 m/s, but the random-goal walk slower (0.34 on seed 7) and falling turning (7 in 60); not shipped"
  claim: ""
  changes: [task.rewards.action_rate.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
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
