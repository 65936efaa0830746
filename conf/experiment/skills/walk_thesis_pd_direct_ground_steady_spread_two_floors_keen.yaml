# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_spread_two_floors_eager_faster further: the speed paid
# three times as much as _two_floors (weight 12), up to 1.5 m/s (policy:walk_thesis_pd's cruise), and
# charged past it; falls stay at -300, now about 17 steps of the top pay.
# physics=soft_contacts is one of its two training floors; low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen
  parent: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_eager_faster
  init_from_parent: false
  change: "walk_thesis_pd_direct_ground_steady_spread_two_floors_eager_faster with the speed paid 1.5 times as much again (weight 8 -> 12, overspeed -16 -> -24), up to 1.5 m/s (max_speed 1.4 -> 1.5)"
  note: "2026-12-25 (seventeenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 12.4 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time; 12.2 min of training), seed 0, from policy:walk_thesis_pd_ground (its critic included). Nominal floor, the 2 m attempt, seed 7: 0.908 m/s straight, 0.506 toward random goals, fell 0/10 and 0/10, walking on 1.174, fell 3/10; seed 1000: 0.931 / 0.529, fell 0 and 0, walking on 1.188, 2/10. Soft ground (a training floor): 0.977 / 0.506 (108 % / 100 %), fell 2 and 0 (two extra: one over item 4), walking on 1.212 m/s, fell 10/10; low_friction (outside the draws) 0.860 / 0.477 (95 % / 94 %), fell 0 and 0, walking on 1/10. Leg |da| 0.40, 11 % saturated, pitch 4.7 deg. From standstill (experiments/results/start_profile.py, seed 7): 0.22 0.57 0.81 0.99 1.10 1.16 1.18 ... 1.24 m/s, 2 m in 2.17 s. Toward random goals the fastest drawn-ground walk yet (0.51 / 0.53), straight no faster than _eager_faster, and soft ground two straight falls; under item 3's 1.0 / 0.55: not kept"
  claim: ""
  changes: [task.rewards.velocity_forward, task.rewards.overspeed]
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
    velocity_forward: {weight: 12.0, max_speed: 1.5}  # three times _two_floors' pay, up to 1.5 m/s
    overspeed: {weight: -24.0, max_speed: 1.5}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 17 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
