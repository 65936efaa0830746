# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more (4 M frames: 0.987 /
# 0.525 m/s over 2 m, walking on 3/10, 9/10 for training seed 1) with falls at -1200 instead of -300
# (about 67 steps of the top pay): does the walk keep its feet walking on, and its speed?
# physics=soft_contacts is one of its two training floors; low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more_carefuller
  parent: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long's result (its critic included), as _keen_long_more but with falls at -1200 (was -300)"
  note: "2026-12-25 (seventeenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 14.5 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time; 14.3 min of training), seed 0, from walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long's seed-0 run (init_from=its checkpoint): 4 M frames from the shipped walk, as _keen_long_more. Nominal floor, the 2 m attempt, seed 7: 0.965 m/s straight, 0.534 toward random goals, fell 1/10 and 0/10, walking on 1.252, fell 1/10; seed 1000: 0.961 / 0.524, fell 0 and 0, walking on 1.243, 1/10. Soft ground (a training floor): 1.030 / 0.433 (107 % / 81 %), fell 0 and 1, walking on 10/10; low_friction (outside the draws) 0.884 / 0.475 (92 % / 89 %), fell 0 and 0, walking on 4/10. Leg |da| 0.41, 14 % saturated, pitch 5.7 deg. Falls at -1200 kept most of the speed (0.965 / 0.534 against _keen_long_more's 0.987 / 0.525 on seed 7) and walked on 1/10 on the nominal floor (from 3/10), every held-out 2 m and random-goal attempt within item 4; still 0.035 / 0.016 m/s short of item 3 on seed 7, walking on soft ground falls 10/10, about 63 min from scratch; not kept"
  claim: ""
  changes: [init_from, task.rewards.fall.weight]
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
    distance_max: 12.0  # in training each straight goal 2-12 m ahead: the longest take the whole episode
  rewards:
    velocity_forward: {weight: 12.0, max_speed: 1.5}  # three times _two_floors' pay, up to 1.5 m/s
    overspeed: {weight: -24.0, max_speed: 1.5}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -1200.0}  # about 67 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
