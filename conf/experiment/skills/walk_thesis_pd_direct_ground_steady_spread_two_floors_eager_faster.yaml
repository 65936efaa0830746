# @package _global_
# Diagnostic: the two changes that each sped the one-stage two-floor walk (seed 1000, over 2 m:
# 0.841 / 0.466 m/s; paid up to 1.4 m/s, _faster, 0.894 / 0.481; paid twice as much, _eager, 0.882 /
# 0.511) together: the speed paid twice as much, up to 1.4 m/s, and charged past it.
# physics=soft_contacts is one of its two training floors; low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_eager_faster
  parent: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_eager
  init_from_parent: false
  change: "walk_thesis_pd_direct_ground_steady_spread_two_floors_eager paid up to 1.4 m/s and charged past it (max_speed 1.25 -> 1.4, as _faster)"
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
    velocity_forward: {weight: 8.0, max_speed: 1.4}  # twice the pay, up to 1.4 m/s
    overspeed: {weight: -16.0, max_speed: 1.4}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 27 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
