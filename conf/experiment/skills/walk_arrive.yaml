# @package _global_
# Skill recipe: the shipped walk (skills/walk's result, policy:walk) trained on with reaching the
# goal as a time-out rather than a terminal state. With gamma 0.99 at 120 Hz the value of going
# on is about 100 steps of the alive bonus and the velocity reward; a terminal goal took all of
# that away, so arriving cost the robot more than the approach paid and the walk slowed and
# stalled near its goals (the shipped walk, 40 random goals on seed 7: a stall of 10 s at 0.72 m,
# attempts to goals 0.3 m away at 0.02-0.24 m/s). As a time-out the value is bootstrapped past
# the goal: arriving is neutral and the velocity reward alone says how fast.
# Target (issue 12): >= 0.4 m/s toward random goals, >= 0.6 m/s straight, fell <= 1/10.
experiment:
  name: skills/walk_arrive
  parent: skills/walk
  init_from_parent: true
  change: "from the shipped walk: goal_reached a time-out (bootstrapped), half the episodes random goals from the start, 3 M frames"
  note: "3 M frames, 19.3 min beside one training (AMD EPYC, one thread each), from the shipped walk (init_from=policy:walk: its actor, a fresh critic): eval seed 1000 0.661 m/s straight, 0.433 toward random goals, fell 0/10 and 0/10; seed 7 0.666 / 0.300, fell 0/10 and 3/10 (40 attempts on seed 7: 0.423, fell 4/40, no stall; the shipped walk on the same 40 goals: 0.366, fell 3/40, one 10 s stall); seed 2 (40) 0.664 / 0.437, fell 0/40 and 4/40; leg |da| 0.13, 4.5 % saturated (the shipped walk: 0.15, 0.4 %). Every random-goal fall came turning toward a goal 100-160 degrees off the heading"
  claim: ""
  changes: [algo.critic_warmup, curriculum.stages, frames, task.params.goal_mode, task.terminations.goal_reached.time_out]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 3_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
