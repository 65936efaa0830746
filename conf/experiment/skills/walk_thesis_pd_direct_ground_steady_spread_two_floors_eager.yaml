# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_spread_two_floors (0.850 m/s over 2 m, 0.52 m/s in
# its first half second against policy:walk_thesis_pd's 0.74) with the speed paid twice as much
# (velocity weight 4 -> 8, the charge past 1.25 m/s with it, -8 -> -16): a fall (-300) then costs
# half as many steps of pay. Is the slow start caution bought by the fall's price?
# physics=soft_contacts is one of its two training floors; low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_eager
  parent: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors
  init_from_parent: false
  change: "walk_thesis_pd_direct_ground_steady_spread_two_floors with the speed paid twice as much (velocity_forward weight 4 -> 8, overspeed -8 -> -16)"
  note: "2026-12-25 (seventeenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 13.9 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time; 13.7 min of training), seed 0, from policy:walk_thesis_pd_ground (its critic included). Nominal floor, the 2 m attempt, seed 7: 0.868 m/s straight, 0.481 toward random goals, fell 0/10 and 0/10, walking on 1.072, fell 0/10; seed 1000: 0.882 / 0.511, fell 0 and 0, walking on 1.066, 1/10 (_two_floors: 0.850 / 0.493 and 0.841 / 0.466). Soft ground (a training floor): 0.957 / 0.488 (110 % / 101 %), fell 0 and 0, walking on 1.230 m/s, fell 10/10; low_friction (outside the draws) 0.827 / 0.432 (95 % / 90 %), fell 0 and 0, walking on 4/10. Leg |da| 0.39, 12.2 % saturated, pitch 4.4 deg. From standstill (experiments/results/start_profile.py, seed 7): 0.26 0.60 0.80 0.95 1.01 1.06 1.09 ... 1.14 m/s, 2 m in 2.28 s. Twice the pay started it a little faster (0.60 against 0.52 m/s in the second quarter second) and gained 0.02-0.05 m/s toward random goals, every held-out attempt held; walking on soft ground falls 10/10; under item 3's 1.0 / 0.55: not kept"
  claim: ""
  changes: [task.rewards.velocity_forward.weight, task.rewards.overspeed.weight]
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
    velocity_forward: {weight: 8.0, max_speed: 1.25}  # twice the pay: a fall costs about 30 steps of it
    overspeed: {weight: -16.0, max_speed: 1.25}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 30 steps of the top velocity reward at twice the pay
  terminations:
    goal_reached: {time_out: true}
