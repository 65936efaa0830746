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
  note: "2 M frames, 34.2 min beside two or three trainings (AMD EPYC, one thread each), from the shipped thesis-physics walk (init_from=policy:walk_thesis_pd, a fresh critic): eval seed 1000 0.827 m/s straight, 0.457 toward random goals, fell 0/10 and 0/10; seed 7 0.842 / 0.416, fell 0 and 0; seed 2 (40) 0.835 / 0.522, fell 0/40 and 1/40; leg |da| 0.36, 3.4 % saturated (the walk it started from, seed 7: 0.505 / 0.290, fell 1 and 1, |da| 0.36): shipped as policy:walk_thesis_pd (2026-12-19). Held out (seed 7): low_friction 0.825 / 0.386, fell 0 and 1; soft_contacts 0.772 / 0.242, fell 7/10 and 6/10"
  claim: ""
  changes: [frames, init_from, task.rewards.alive.weight, task.rewards.goal_reached.weight, task.terminations.goal_reached.time_out]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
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
