# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m (1.003 / 0.531 m/s
# over 2 m on seed 7, walking on 7/10, two straight falls on soft ground) with falls at -1200
# instead of -300, as _keen_long_more_carefuller (4 M frames: 0.965 / 0.534, walking on 1/10, both
# held-out floors within item 4): does the one-stage walk keep its speed and find that footing?
# physics=soft_contacts is one of its two training floors; low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m_carefuller
  parent: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m
  init_from_parent: false
  change: "walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m with falls at -1200 (from -300)"
  note: ""
  claim: ""
  changes: [task.rewards.fall]
init_from: policy:walk_thesis_pd_ground  # as the parent
randomization:
  nominal_share: 0.5  # half the resets keep the nominal floor
  friction: {low: 1.0, high: 1.0}  # the nominal floor friction
  contact_time: {low: 2.5, high: 2.5}  # the other half: 50 ms contacts (physics=soft_contacts)
algo:
  symmetry_coef: 0.0  # no mirror loss, as the parent
  gamma: 0.98  # a shorter horizon, as walk_thesis_pd_symmetric_short
frames: 3_000_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness, for the critic only
  params:
    goal_mode: mixed
    fixed_share: 0.3  # random goals on 70 % of the episodes
    distance_max: 12.0  # in training each straight goal 2-12 m ahead: the longest take the whole episode
  rewards:
    velocity_forward: {weight: 12.0, max_speed: 1.5}  # three times _two_floors' pay, up to 1.5 m/s
    overspeed: {weight: -24.0, max_speed: 1.5}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -1200.0}  # about 67 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
