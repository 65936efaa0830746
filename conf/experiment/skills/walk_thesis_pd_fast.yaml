# @package _global_
# Skill recipe: the shipped thesis-physics walk (policy:walk_thesis_pd, made by
# +experiment/skills=walk_thesis_pd) trained on to walk fast. Why it walked at 0.38 m/s: reaching
# the goal ends the episode, so the velocity reward summed over an episode is the distance walked
# (2 m) whatever the speed, and the alive bonus pays for every step taken on the way: slow paid.
# Here reaching the goal pays a bonus (goal_reached 20: discounted by 0.99 per 1/60 s step, it is
# worth 45 % more one second earlier) and the alive bonus is small; half the episodes head for a
# random goal (the thesis's second stage).
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_fast
  parent: skills/walk_thesis_pd
  init_from_parent: false
  change: "from the shipped thesis-physics walk: goal bonus 20, alive 0.5 -> 0.1, velocity cap 1.5 m/s, half random goals"
  note: "1.5 M frames, 13.4 min beside one training; shipped as policy:walk_thesis_pd until 2026-12-19 (replaced by skills/walk_thesis_pd_arrive's result): eval seed 1000 0.53 m/s straight, 0.29 random, fell 0/10 and 1/10, pitch 10.3 deg; seed 7 0.51 / 0.29, fell 1/10 and 1/10; the walk_thesis_pd it started from: 0.38 / 0.25 (seed 7), fell 0 / 0, pitch 5.2 deg"
  claim: ""
  changes: [algo.critic_warmup, curriculum.stages, init_from, frames, task.params.goal_mode, task.rewards]
init_from: policy:walk_thesis_pd
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 1_500_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {max_speed: 1.5}
    alive: {weight: 0.1}
    goal_reached: {weight: 20.0}
    fall: {weight: -30.0}
