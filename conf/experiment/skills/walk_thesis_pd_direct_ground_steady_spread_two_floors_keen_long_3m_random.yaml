# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m (1.003 / 0.531 m/s
# over 2 m on seed 7, 0.991 / 0.555 on seed 1000) with random goals on 80 % of the episodes instead
# of 70 %: 1 M frames at 85 % after the 4 M walk lifted its random-goal walk 0.525 -> 0.548 and cost
# 0.036 m/s straight. physics=soft_contacts is one of its two training floors; low_friction lies
# outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m_random
  parent: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m
  init_from_parent: false
  change: "walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m with random goals on 80 % of the episodes (fixed_share 0.3 -> 0.2)"
  note: "2026-12-25 (eighteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, seed 0, one thread each beside one to three other trainings and evaluations (sim.nthread=1 update_threads=1; /usr/bin/time). 3.0 M frames, 21.2 min with its evaluation, from policy:walk_thesis_pd_ground (about 62 min from scratch alone, as _3m). Nominal floor, the 2 m attempt: seed 7 0.944 m/s straight, 0.524 toward random goals, fell 0/10 and 0/10, walking on 1.207, fell 4/10; seed 1000 0.940 / 0.553, fell 0 and 0, walking on 1.213, 3/10; leg |da| 0.38, 12.3 % saturated. Held out (seed 7): soft ground 1.036 / 0.512 (110 % / 98 %), fell 0 and 1, walking on 10/10; low_friction 0.857 / 0.466 (91 % / 89 %), fell 0 and 1, walking on 0/10. Slower than _3m on both seeds straight (1.003, 0.991) and no faster toward random goals on seed 7 (0.531): the extra random goals do not buy the random-goal walk here. Not kept"
  claim: ""
  changes: [task.params.fixed_share]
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
    fixed_share: 0.2  # random goals on 80 % of the episodes
    distance_max: 12.0  # in training each straight goal 2-12 m ahead: the longest take the whole episode
  rewards:
    velocity_forward: {weight: 12.0, max_speed: 1.5}  # three times _two_floors' pay, up to 1.5 m/s
    overspeed: {weight: -24.0, max_speed: 1.5}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 17 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
