# @package _global_
# Skill recipe: skills/walk_thesis_pd_clearance_narrow (shipped as policy:walk_thesis_pd: 0.98 m/s
# straight, 0.55-0.66 toward random goals, 1 fall in 120 attempts) trained on with the fall penalty
# a third of what it was (-30 -> -10). The walk has falls to spare (issue 12 allows 2/10) and is
# 2 % short of 1.0 m/s straight, most of it in its start (0.50 m/s over the first 0.5 s, 1.17-1.20
# m/s cruising): does a cheaper fall buy a bolder start?
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_clearance_bold
  parent: skills/walk_thesis_pd_clearance_narrow
  init_from_parent: true
  change: "from walk_thesis_pd_clearance_narrow's result: fall -30 -> -10, 1.5 M frames"
  note: ""
  claim: ""
  changes: [task.rewards.fall.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  init_from_std: 0.12
frames: 1_500_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -10.0}
    foot_clearance: {weight: 1.0, height: 0.03}
    action_l2: {weight: -0.1}
  terminations:
    goal_reached: {time_out: true}
