# @package _global_
# Skill recipe: skills/walk_thesis_pd_arrive (the goal as a time-out in the thesis physics:
# 0.83 m/s straight and 0.46 toward random goals after 2 M frames, from 0.53 / 0.29, no falls)
# trained on for 2 M more frames with the same rewards: its speed was still rising.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_arrive_more
  parent: skills/walk_thesis_pd_arrive
  init_from_parent: true
  change: "walk_thesis_pd_arrive's run trained on for 2 M more frames, the same rewards"
  note: ""
  claim: ""
  changes: [algo.critic_warmup]
init_from: null  # the parent's result (init_from_parent)
algo:
  critic_warmup: 0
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
