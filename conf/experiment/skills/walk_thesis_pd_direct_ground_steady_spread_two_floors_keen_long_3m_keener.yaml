# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m (1.003 / 0.531 m/s
# over 2 m on seed 7, 0.991 / 0.555 on seed 1000) paid as _two_floors_keener: five times
# _two_floors' pay up to 1.6 m/s, charged past it (at 2 M frames and 2-8 m goals keener walked 0.943
# m/s over 2 m against _keen's 0.908). physics=soft_contacts is one of its two training floors;
# low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m_keener
  parent: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m
  init_from_parent: false
  change: "walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m with the speed paid 5/3 as much (weight 12 -> 20, overspeed -24 -> -40), up to 1.6 m/s (max_speed 1.5 -> 1.6)"
  note: "2026-12-25 (eighteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, seed 0, one thread each beside one to three other trainings and evaluations (sim.nthread=1 update_threads=1; /usr/bin/time). 3.0 M frames, 21.0 min with its evaluation (20.6 of training), from policy:walk_thesis_pd_ground (about 62 min from scratch alone, as _3m). Nominal floor, the 2 m attempt: seed 7 0.966 m/s straight, 0.534 toward random goals, fell 0/10 and 0/10, walking on 1.217, fell 6/10; seed 1000 0.970 / 0.553, fell 0 and 0, walking on 1.225, 2/10; leg |da| 0.43, 12.6 % saturated. Held out (seed 7): soft ground 1.004 / 0.518 (104 % / 97 %), fell 1 and 0, walking on 10/10; low_friction 0.891 / 0.472 (92 % / 88 %), fell 0 and 0, walking on 4/10. Every 2 m and random-goal attempt within item 4; slower straight than _3m (1.003 / 0.991): the higher pay does not speed the 3 M walk. Not kept"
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
frames: 3_000_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness, for the critic only
  params:
    goal_mode: mixed
    fixed_share: 0.3  # random goals on 70 % of the episodes
    distance_max: 12.0  # in training each straight goal 2-12 m ahead: the longest take the whole episode
  rewards:
    velocity_forward: {weight: 20.0, max_speed: 1.6}  # five times _two_floors' pay, up to 1.6 m/s
    overspeed: {weight: -40.0, max_speed: 1.6}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 9 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
