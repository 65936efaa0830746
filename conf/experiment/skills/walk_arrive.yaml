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
  note: ""
  claim: ""
  changes: [algo.critic_warmup, curriculum.stages, frames, task.params.goal_mode, task.terminations.goal_reached.time_out]
init_from: null  # the parent's result (init_from_parent)
algo:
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
