# @package _global_
# Skill recipe: skills/walk_commands (goals as commands; faster toward random goals than the
# shipped walk, 0.36-0.40 m/s, but it fell 3-7 times in 10) trained on to stay up: a fall costs
# -200 instead of -60, the action-rate penalty doubles, the velocity reward stops at 0.6 m/s
# instead of 0.7, and half the episodes start with the straight goal again.
# Target (issue 12): >= 0.4 m/s toward random goals, >= 0.6 m/s straight, fell <= 1/10.
experiment:
  name: skills/walk_commands_steady
  parent: skills/walk_commands
  init_from_parent: true
  change: "from walk_commands: fall -60 -> -200, action rate -0.01 -> -0.02, velocity cap 0.7 -> 0.6 m/s, straight share 0.2 -> 0.5"
  note: "2 M frames, 10.0 min beside one training and a helper (from the walk_commands run): eval seed 1000 0.404 m/s straight, 0.380 random, fell 1/10 and 3/10; seed 7 0.407 / 0.316, fell 5/10 and 4/10: fewer falls than walk_commands but the straight walk lost a third of its speed; not kept"
  claim: ""
  changes: [algo.critic_warmup, frames, init_from, task.params.fixed_share, task.rewards]
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 0
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {max_speed: 0.6}
    goal_reached: {weight: 5.0}
    fall: {weight: -200.0}
    action_rate: {weight: -0.02}
  terminations:
    goal_reached: null
  events:
    next_goal: {mode: step, distance: 0.1}
