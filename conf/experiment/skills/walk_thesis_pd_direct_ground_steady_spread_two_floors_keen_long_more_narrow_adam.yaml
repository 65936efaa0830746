# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more_narrow with
# Adam's moments carried over from the parent's run (algo.init_from_optim): with its std narrowed to
# 0.12 the fresh Adam's first update reached KL 2.7. Does the narrow stage gain without that jump?
# physics=soft_contacts is one of its two training floors; low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more_narrow_adam
  parent: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more_narrow
  init_from_parent: true
  change: "walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more_narrow with the parent run's Adam moments (algo.init_from_optim)"
  note: "2026-12-25 (eighteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, seed 0, one thread each beside one other training (sim.nthread=1 update_threads=1; /usr/bin/time). 1.0 M frames, 6.8 min with its evaluation, from _keen_long_more's seed-0 run with its Adam moments: first update KL 0.20 (2.70 with a fresh Adam, _more_narrow), then 0.02-0.03. Nominal floor, the 2 m attempt, seed 1000: 0.994 m/s straight, 0.535 toward random goals, fell 0/10 and 0/10, walking on 1.269 m/s, fell 3/10; leg |da| 0.43, 11.7 % saturated: the parent's walk kept (0.997 / 0.530, 3/10), where the fresh Adam lost 0.041 m/s straight. Seed 7: 0.982 / 0.540, fell 0 and 0, walking on 1.304, 1/10 (the parent: 0.987 / 0.525, 3/10). Held out (seed 7): soft ground 1.065 / 0.540 (108 % / 100 %), fell 0 and 0, walking on 10/10; low_friction 0.924 / 0.489 (94 % / 91 %), fell 0 and 0, walking on 4/10. Both held-out floors within item 4 on the 2 m attempt; 0.018 / 0.010 m/s short of item 3 on seed 7, 0.006 / 0.015 on seed 1000; 5 M frames, about 67 min from scratch. Not kept"
  claim: ""
  changes: [algo.init_from_optim]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.5  # half the resets keep the nominal floor
  friction: {low: 1.0, high: 1.0}  # the nominal floor friction
  contact_time: {low: 2.5, high: 2.5}  # the other half: 50 ms contacts (physics=soft_contacts)
algo:
  symmetry_coef: 0.0  # no mirror loss, as the parent
  gamma: 0.98  # a shorter horizon, as walk_thesis_pd_symmetric_short
  init_from_optim: true  # Adam's moments from the parent's run: no fresh-Adam jump at the start
  init_from_std: 0.12  # a narrower search than the parent's ~0.26
frames: 1_000_000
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
