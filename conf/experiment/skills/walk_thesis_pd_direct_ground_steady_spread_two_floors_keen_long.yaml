# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_spread_two_floors_keen (seed 1000 over 2 m: 0.931 /
# 0.529 m/s) with straight goals drawn up to 12 m ahead instead of 8: walked on over soft ground for
# the whole 10 s episode these walks fall 8-10/10, after 4-6 s, about as long as their longest
# training walks. physics=soft_contacts is one of its two training floors; low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long
  parent: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen
  init_from_parent: false
  change: "walk_thesis_pd_direct_ground_steady_spread_two_floors_keen with straight goals drawn 2-12 m ahead (distance_max 8 -> 12)"
  note: "2026-12-25 (seventeenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 13.5 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time; 13.2 min of training), seed 0, from policy:walk_thesis_pd_ground (its critic included). Nominal floor, the 2 m attempt, seed 7: 0.956 m/s straight, 0.503 toward random goals, fell 0/10 and 0/10, walking on 1.254, fell 5/10; seed 1000: 0.949 / 0.516, fell 0 and 0, walking on 1.241, 4/10. Soft ground (a training floor): 0.980 / 0.452 (103 % / 90 %), fell 1 and 1, walking on 1.229 m/s, fell 10/10; low_friction (outside the draws) 0.885 / 0.474 (93 % / 94 %), fell 0 and 0, walking on 7/10. Leg |da| 0.40, 12.6 % saturated, pitch 6.0 deg. From standstill (experiments/results/start_profile.py, seed 7): 0.26 0.62 0.87 1.03 1.17 1.22 1.25 ... 1.35 m/s, 2 m in 2.07 s. The long goals taught a faster cruise (1.25-1.35 m/s), the fastest sure-footed 2 m attempt yet (0.956, every held-out 2 m and random-goal attempt within one extra fall and over 80 %), but not walking on: it falls 4-5/10 nominal, 7/10 slippery, 10/10 soft; under item 3's 1.0 / 0.55: not kept. Training seed 1 (seed=1, 11.6 min beside one training): seed 1001 (its own evaluation) 0.943 / 0.537, fell 0 and 0, walking on 1.297, 6/10; seed 7 0.948 / 0.518, fell 0 and 0, walking on 1.289, 8/10; soft ground 1.053 / 0.520 (111 % / 100 %), fell 0 and 0, walking on 10/10; low_friction 0.891 / 0.461 (94 % / 89 %), fell 0 and 0, walking on 4/10; leg |da| 0.42, 14 % saturated: the 2 m and random-goal figures replicate within 0.01-0.02 m/s, walking on falls more (6-8/10)"
  claim: ""
  changes: [task.params.distance_max]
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
    distance_max: 12.0  # in training each straight goal 2-12 m ahead: the longest take the whole episode
  rewards:
    velocity_forward: {weight: 12.0, max_speed: 1.5}  # three times _two_floors' pay, up to 1.5 m/s
    overspeed: {weight: -24.0, max_speed: 1.5}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 17 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
