# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_spread_two_floors_keen (seed 1000 over 2 m: 0.931 /
# 0.529 m/s; the pay doubled and tripled each sped the walk) with the speed paid five times
# _two_floors' (weight 20), up to 1.6 m/s, and charged past it: where does the trend end?
# physics=soft_contacts is one of its two training floors; low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keener
  parent: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen
  init_from_parent: false
  change: "walk_thesis_pd_direct_ground_steady_spread_two_floors_keen with the speed paid 5/3 as much again (weight 12 -> 20, overspeed -24 -> -40), up to 1.6 m/s (max_speed 1.5 -> 1.6)"
  note: "2026-12-25 (seventeenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 13.0 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time; 12.7 min of training), seed 0, from policy:walk_thesis_pd_ground (its critic included). Nominal floor, the 2 m attempt, seed 7: 0.943 m/s straight, 0.493 toward random goals, fell 0/10 and 0/10, walking on 1.154, fell 5/10; seed 1000: 0.942 / 0.507, fell 0 and 0, walking on 1.121, 5/10. Soft ground (a training floor): 0.998 / 0.472 (106 % / 96 %), fell 1 and 0, walking on 1.193 m/s, fell 10/10; low_friction (outside the draws) 0.854 / 0.437 (91 % / 89 %), fell 0 and 0, walking on 3/10. Leg |da| 0.40, 12 % saturated, pitch 5.8 deg. From standstill (experiments/results/start_profile.py, seed 7): 0.27 0.63 0.84 0.98 1.09 1.13 1.17 ... 1.23 m/s, 2 m in 2.16 s. Five times the pay bought 0.01-0.04 m/s over 2 m and nothing toward random goals, and walking on now falls 5/10 on the nominal floor (a fall is 9 steps of pay): the trend ends here; under item 3's 1.0 / 0.55: not kept"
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
    velocity_forward: {weight: 20.0, max_speed: 1.6}  # five times _two_floors' pay, up to 1.6 m/s
    overspeed: {weight: -40.0, max_speed: 1.6}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 9 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
