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
  note: "2026-12-25 (seventeenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 12.2 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time; 12.0 min of training), seed 0, from policy:walk_thesis_pd_ground (its critic included). Nominal floor, the 2 m attempt, seed 7: 0.929 m/s straight, 0.492 toward random goals, fell 0/10 and 0/10, walking on 1.134, fell 3/10; seed 1000: 0.923 / 0.489, fell 0 and 1, walking on 1.134, 2/10. Soft ground (a training floor): 1.022 / 0.498 (110 % / 101 %), fell 0 and 0, walking on 1.228 m/s, fell 8/10; low_friction (outside the draws) 0.864 / 0.455 (93 % / 92 %), fell 0 and 0, walking on 3/10. Leg |da| 0.40, 13 % saturated, pitch 5.5 deg. From standstill (experiments/results/start_profile.py, seed 7): 0.27 0.62 0.86 1.01 1.10 1.16 1.19 ... 1.21 m/s, 2 m in 2.14 s. The two changes add (0.85 to 0.93 m/s over 2 m on seed 7), every held-out 2 m and random-goal attempt held; walking on falls 2-3/10 on the nominal floor now; under item 3's 1.0 / 0.55: not kept"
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
