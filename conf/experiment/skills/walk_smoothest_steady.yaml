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
  note: "1.5 M frames, 5.8 min alone (AMD EPYC, 2 vCPU), from walk_smoothest's run (init_from=its checkpoint): eval seed 1000 0.616 m/s straight, 0.397 toward random goals, fell 0/10 and 0/10; seed 7 0.623 / 0.392, fell 0 and 1; seed 2 (40) 0.622 / 0.441, fell 0/40 and 0/40; leg |da| 0.100, 8.1-8.2 % saturated (walk_smoothest: 0.640-0.644 / 0.340-0.429, 7 turning falls in 60): the turning falls gone and the smoothness reference kept, the random-goal walk 1-2 % under 0.4 m/s on two seeds of three (as policy:walk is on one). Held out (seed 7): strict_servo 0.423 / 0.255, fell 10/10 and 6/10; low_friction 0.631 / 0.355, fell 0 and 2; soft_contacts 0.671 / 0.290, fell 10/10 and 3/10 (policy:walk: 10/10 and 2/10, 0 and 1, 10/10 and 4/10): more held-out turning falls; not shipped"
  claim: ""
  changes: [task.params.fixed_share, task.rewards.fall.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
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
