# @package _global_
# Skill recipe: the shipped thesis-physics walk (skills/walk_thesis_pd_fast's result,
# policy:walk_thesis_pd: 0.51-0.53 m/s straight, 0.29 m/s toward random goals) trained on with
# the goal as a time-out instead of a terminal state (skills/walk_arrive's change, which took the
# default walk from 0.37 to 0.42-0.44 m/s toward random goals and from 0.62 to 0.66 straight).
# walk_thesis_pd_fast paid for arriving with a goal bonus of 20 and a small alive bonus; here
# arriving is neutral, the alive bonus is the default's again and the velocity reward says how fast.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_arrive
  parent: skills/walk_thesis_pd_fast
  init_from_parent: true
  change: "from the shipped thesis-physics walk: goal_reached a time-out, no goal bonus, alive 0.1 -> 0.5, 2 M frames"
  note: ""
  claim: ""
  changes: [frames, init_from, task.rewards.alive.weight, task.rewards.goal_reached.weight, task.terminations.goal_reached.time_out]
init_from: null  # the parent's result (init_from_parent)
algo:
  critic_warmup: 10
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {max_speed: 1.5}
    alive: {weight: 0.5}
    goal_reached: {weight: 0.0}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
