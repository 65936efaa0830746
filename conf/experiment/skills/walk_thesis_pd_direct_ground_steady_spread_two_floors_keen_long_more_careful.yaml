# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more (4 M frames: 0.987 /
# 0.525 m/s over 2 m, walking on 3/10, 9/10 for training seed 1) with falls at -600 instead of -300
# (about 33 steps of the top pay): does the walk keep its feet walking on, and its speed?
# physics=soft_contacts is one of its two training floors; low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more_careful
  parent: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long's result (its critic included), as _keen_long_more but with falls at -600 (was -300)"
  note: "2026-12-25 (seventeenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 14.4 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time; 14.2 min of training), seed 0, from walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long's seed-0 run (init_from=its checkpoint): 4 M frames from the shipped walk, as _keen_long_more. Nominal floor, the 2 m attempt, seed 7: 0.893 m/s straight, 0.516 toward random goals, fell 0/10 and 0/10, walking on 1.157, fell 1/10; seed 1000: 0.898 / 0.504, fell 0 and 0, walking on 1.156, 1/10. Soft ground (a training floor): 0.988 / 0.502 (111 % / 97 %), fell 0 and 2 (two extra: one over item 4), walking on 10/10; low_friction (outside the draws) 0.857 / 0.466 (96 % / 90 %), fell 0 and 0, walking on 3/10. Leg |da| 0.41, 9 % saturated, pitch 4.7 deg. Falls at -600 took walking on from 3/10 to 1/10 on the nominal floor and 0.09 m/s off the 2 m attempt (_keen_long_more: 0.987); not kept"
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
    fall: {weight: -600.0}  # about 33 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
