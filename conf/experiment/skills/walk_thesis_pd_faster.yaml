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
  note: ""
  claim: ""
  changes: [frames, task.params.fixed_share]
init_from: policy:walk_thesis_pd
algo:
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
