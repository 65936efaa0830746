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
  note: "2026-12-25 (seventeenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 14.2 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time; 13.9 min of training), seed 0, from policy:walk_thesis_pd_ground (its critic included). Nominal floor, the 2 m attempt, seed 7: 0.895 m/s straight, 0.477 toward random goals, fell 0/10 and 0/10, walking on 1.063, fell 2/10; seed 1000: 0.894 / 0.481, fell 0 and 0, walking on 1.157, 1/10 (_two_floors, paid up to 1.25: 0.850 / 0.493 and 0.841 / 0.466). Soft ground (a training floor): 0.965 / 0.494 (108 % / 104 %), fell 0 and 0, walking on 1.213 m/s, fell 10/10; low_friction (outside the draws) 0.845 / 0.433 (94 % / 91 %), fell 0 and 0, walking on 0/10. Leg |da| 0.38, 9.4 % saturated, pitch 5.7 deg. From standstill (experiments/results/start_profile.py, seed 7): 0.25 0.57 0.78 0.95 1.03 1.11 1.15 ... 1.22 m/s, 2 m in 2.21 s. Paid up to 1.4 m/s the walk cruises 0.1 m/s faster and gains 0.045 over 2 m with every held-out attempt held; walking on soft ground for the whole episode falls 10/10; under item 3's 1.0 / 0.55: not kept"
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
