# @package _global_
# Skill recipe: the walk in the thesis's physics (robot=thesis_pd: ideal PD drives, 2.5 N m on
# every joint, no torque-speed line; sim=thesis: 60 Hz policy over 120 Hz physics), straight goal
# then random goals. Target (issue 12): beat the thesis, >= 1.0 m/s straight and >= 0.55 m/s
# toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /curriculum: walk_random_goal
  - _self_

experiment:
  name: skills/walk_thesis_pd
  parent: null
  init_from_parent: false
  change: "default walk in robot=thesis_pd sim=thesis, forward-velocity cap 1.3 m/s, straight then random goals"
  note: ""
  claim: ""
  changes: []
frames: 3_000_000
task:
  rewards:
    velocity_forward: {max_speed: 1.3}
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
