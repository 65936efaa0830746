# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more 2 M frames more again,
# the recipe unchanged (seed 1000 over 2 m after 4 M: 0.997 / 0.530 m/s, from 0.949 / 0.516 after 2 M):
# still gaining? physics=soft_contacts is one of its two training floors; low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more_again
  parent: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more's result (its critic included): 2 M frames more, the recipe unchanged"
  note: "2026-12-25 (seventeenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 13.5 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time; 13.3 min of training), seed 0, from walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more's seed-0 run (init_from=its checkpoint): 6 M frames from the shipped walk. Nominal floor, the 2 m attempt, seed 7: 0.958 m/s straight, 0.503 toward random goals, fell 0/10 and 1/10, walking on 1.273, fell 5/10; seed 1000: 0.951 / 0.543, fell 0 and 0, walking on 1.269, 0/10. Soft ground (a training floor): 1.046 / 0.424 (109 % / 84 %), fell 0 and 2, walking on 10/10; low_friction (outside the draws) 0.929 / 0.454 (97 % / 90 %), fell 0 and 0, walking on 1/10. Leg |da| 0.44, 13 % saturated, pitch 6.0 deg. No longer gaining: 0.03-0.05 m/s slower over 2 m than at 4 M frames (0.987 / 0.997), random goals the same within the seeds' spread; not kept"
  claim: ""
  changes: []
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
    fall: {weight: -300.0}  # about 17 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
