# @package _global_
# Skill recipe: skills/walk_arrive (the goal as a time-out: 0.66 m/s straight, 0.42-0.44 m/s
# toward random goals, but 8 falls in 90 random-goal attempts, all turning toward goals 100-160
# degrees off its heading) trained on with a fall costing twice as much (-30 -> -60) and more
# turning practice (70 % random goals instead of 50 %).
# Target (issue 12): >= 0.4 m/s toward random goals, >= 0.6 m/s straight, fell <= 1/10.
experiment:
  name: skills/walk_arrive_steady
  parent: skills/walk_arrive
  init_from_parent: true
  change: "from walk_arrive's result: fall -30 -> -60, random-goal share 0.5 -> 0.7, 2 M frames"
  note: "2 M frames, 24.0 min beside two or three trainings (AMD EPYC, one thread each), from walk_arrive's run: eval seed 1000 0.661 m/s straight, 0.429 toward random goals, fell 0/10 and 0/10; seed 7 0.667 / 0.398, fell 0/10 and 0/10 (40 random goals on seed 7: 0.455, fell 0/40); seed 2 (40) 0.662 / 0.475, fell 0/40 and 0/40; leg |da| 0.15, 7.7 % saturated, pitch 11.5 deg (walk_arrive: 8 random-goal falls in 90): shipped as policy:walk (2026-12-19). Held out (seed 7): strict_servo 0.573 / 0.344, fell 10/10 and 2/10; low_friction 0.713 / 0.391, fell 0 and 1; soft_contacts 0.665 / 0.322, fell 10/10 and 4/10"
  claim: ""
  changes: [algo.critic_warmup, frames, task.params.fixed_share, task.rewards.fall.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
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
