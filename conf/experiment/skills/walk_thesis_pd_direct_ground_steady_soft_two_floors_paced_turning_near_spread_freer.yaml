# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning_near_spread's change
# (straight goals drawn 2-8 m ahead: walking on back to 1/10, both held-out floors held, but 0.76 m/s
# over 2 m where its parent _near made 0.86) with the speed paid up to 1.25 m/s instead of 1.1 and
# charged past that: is it the pace held on the long walks that slowed the start?
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning_near_spread_freer
  parent: skills/walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning_near
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning_near's result (its critic included): straight goals drawn 2-8 m ahead, the speed paid up to 1.25 m/s and charged past it (max_speed 1.1 -> 1.25)"
  note: ""
  claim: ""
  changes: [task.params.distance_max, task.rewards.velocity_forward.max_speed, task.rewards.overspeed.max_speed]
init_from: null  # the parent's result (init_from_parent)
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
    distance: 2.0  # the straight goal 2 m ahead, the thesis's goal
    distance_max: 8.0  # in training each straight goal 2-8 m ahead: walking on practised again
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.25}  # paid up to 1.25 m/s: the pace need not slow the start
    overspeed: {weight: -8.0, max_speed: 1.25}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
