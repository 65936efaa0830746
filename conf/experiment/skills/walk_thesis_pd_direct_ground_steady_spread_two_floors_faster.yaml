# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_spread_two_floors (0.850 m/s over 2 m, cruising at
# 1.1) paid up to 1.4 m/s: from standstill these walks reach about 0.4 m/s in the first half second,
# so averaging 1.0 m/s over the thesis's 2 m asks for a cruise near 1.3 m/s (policy:walk_thesis_pd
# cruises 1.3-1.5 and covers 2 m in 1.94 s; experiments/results/start_profile.py). Does soft ground
# hold at that pace? physics=soft_contacts is one of its two training floors; low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_faster
  parent: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors
  init_from_parent: false
  change: "walk_thesis_pd_direct_ground_steady_spread_two_floors with the speed paid up to 1.4 m/s and charged past it (max_speed 1.25 -> 1.4)"
  note: ""
  claim: ""
  changes: [task.rewards.velocity_forward.max_speed, task.rewards.overspeed.max_speed]
init_from: policy:walk_thesis_pd_ground  # as the parent
randomization:
  nominal_share: 0.5  # half the resets keep the nominal floor
  friction: {low: 1.0, high: 1.0}  # the nominal floor friction
  contact_time: {low: 2.5, high: 2.5}  # the other half: 50 ms contacts (physics=soft_contacts)
algo:
  symmetry_coef: 0.0  # no mirror loss, as the parent
  gamma: 0.98  # a shorter horizon, as walk_thesis_pd_symmetric_short
frames: 2_000_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness, for the critic only
  params:
    goal_mode: mixed
    fixed_share: 0.3  # random goals on 70 % of the episodes
    distance_max: 8.0  # in training each straight goal 2-8 m ahead: walking on practised too
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.4}  # paid up to 1.4 m/s: 1.0 over 2 m from standstill needs a 1.3 m/s cruise
    overspeed: {weight: -8.0, max_speed: 1.4}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
