# @package _global_
# Skill recipe: the shipped drawn-ground thesis walk (walk_thesis_pd_direct_ground_steady, 0.85 m/s, holds
# slippery and soft ground) with its straight goal 4 m ahead instead of 2: the 8 m goal took its
# sibling from 0.92 to 1.18 m/s and felled it 9/10 on soft ground; does half the distance give
# 1.0 m/s with the footing kept?
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_mid
  parent: skills/walk_thesis_pd_direct_ground_steady
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady's result (its critic included): the straight goal 4 m ahead (was 2 m)"
  note: ""
  claim: ""
  changes: [task.params.distance]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
algo:
  symmetry_coef: 0.0  # no mirror loss, as the parent
  gamma: 0.98  # a shorter horizon, as walk_thesis_pd_symmetric_short
frames: 2_000_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness, for the critic only
  params:
    goal_mode: mixed
    fixed_share: 0.5
    distance: 4.0  # the straight goal 4 m ahead: half way to walk_thesis_pd_direct_ground_far_steady's 8 m
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
