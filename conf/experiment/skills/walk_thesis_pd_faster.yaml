# @package _global_
# Skill recipe: skills/walk_thesis_pd_fast again, from its result (the shipped policy:walk_thesis_pd),
# for twice its frames and with four episodes in five heading straight: the goal bonus raised the
# straight walk from 0.38 to 0.51 m/s in 1.5 M frames and was still rising.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_faster
  parent: skills/walk_thesis_pd_fast
  init_from_parent: false
  change: "walk_thesis_pd_fast from its shipped result, 3 M frames, straight share 0.5 -> 0.8"
  note: "3 M frames, 31.0 min beside one training and a helper: eval seed 7 0.561 m/s straight, fell 0/10; random goals 0.302, fell 3/10; seed 1000 0.553 / 0.299, fell 0 and 4 (the shipped walk_thesis_pd, seed 7: 0.505 / 0.290, fell 1 and 1): straight 10 % faster without falls, random-goal falls over the 2/10 target; not shipped"
  claim: ""
  changes: [frames, task.params.fixed_share]
init_from: policy:walk_thesis_pd
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 3_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.8
  rewards:
    velocity_forward: {max_speed: 1.5}
    alive: {weight: 0.1}
    goal_reached: {weight: 20.0}
    fall: {weight: -30.0}
