# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long 2 M frames more, the recipe
# unchanged (seed 1000 over 2 m after its first 2 M: 0.949 / 0.516 m/s): is the walk still gaining?
# The chain from scratch is then past item 3's 60 min. physics=soft_contacts is one of its two
# training floors; low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more
  parent: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long's result (its critic included): 2 M frames more, the recipe unchanged"
  note: "2026-12-25 (seventeenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 11.8 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time; 11.5 min of training), seed 0, from walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long's seed-0 run (init_from=its checkpoint): 4 M frames from the shipped walk. Nominal floor, the 2 m attempt, seed 7: 0.987 m/s straight, 0.525 toward random goals, fell 0/10 and 0/10, walking on 1.299, fell 3/10; seed 1000: 0.997 / 0.530, fell 0 and 0, walking on 1.336, 3/10. Soft ground (a training floor): 1.025 / 0.523 (104 % / 100 %), fell 2 and 0 (two extra: one over item 4), walking on 1.278 m/s, fell 10/10; low_friction (outside the draws) 0.926 / 0.460 (94 % / 88 %), fell 0 and 0, walking on 6/10. Leg |da| 0.43, 12 % saturated, pitch 6.7 deg. Still gaining at 4 M frames (0.956 to 0.987 over 2 m on seed 7, 0.503 to 0.525 toward random goals): 0.013 / 0.025 m/s short of item 3 on seed 7, 0.003 / 0.020 on seed 1000, with two straight falls on soft ground; the chain from scratch is about 63 min here (48.9 + two 2 M stages at the 7.4 min one took alone), past 60. From standstill (experiments/results/start_profile.py, seed 7): 0.28 0.65 0.93 1.04 1.17 1.24 1.30 ... 1.4 m/s, 2 m in 2.02 s. Training seed 1 (seed=1, from _keen_long's seed-1 run; 13.4 min beside one training): seed 7 0.982 / 0.496, fell 0 and 0, walking on 1.332, 9/10; seed 1001 0.981 / 0.583, fell 0 and 0, walking on 10/10; soft ground 1.077 / 0.510 (110 % / 103 %), fell 0 and 1; low_friction 0.965 / 0.491 (98 % / 99 %), fell 0 and 0 (walking on 10/10 on both); leg |da| 0.44, 16 % saturated: the 2 m attempt replicates (0.98-0.99 on both training seeds, held out within item 4), random goals 0.50-0.58, and walking on falls 3-10/10. Not kept"
  claim: ""
  changes: [init_from]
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
