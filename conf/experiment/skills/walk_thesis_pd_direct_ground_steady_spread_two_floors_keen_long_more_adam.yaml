# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more with Adam's
# moments carried over from the parent's run (algo.init_from_optim): a fresh Adam moves every weight
# by about lr in each of its first steps, and the first update of every warm-started stage here
# reached KL ~0.19 against ~0.02-0.03 after. Is the stage better without that jump?
# physics=soft_contacts is one of its two training floors; low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more_adam
  parent: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more
  init_from_parent: true
  change: "walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more with the parent run's Adam moments (algo.init_from_optim)"
  note: "2026-12-25 (eighteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, seed 0, one thread each beside one or two other trainings (sim.nthread=1 update_threads=1; /usr/bin/time). 2.0 M frames, 14.3 min with its evaluation, from _keen_long's seed-0 run with its Adam moments (algo.init_from_optim): first update KL 0.09 (0.19 with a fresh Adam, _keen_long_more). Nominal floor, the 2 m attempt: seed 7 0.914 m/s straight, 0.499 toward random goals, fell 0/10 and 1/10, walking on 1.204, fell 3/10; seed 1000 0.929 / 0.510, fell 0 and 0, walking on 1.196, 3/10; leg |da| 0.40, 13.8 % saturated. Held out (seed 7): soft ground 1.011 / 0.485 (111 % / 97 %), fell 0 and 0, walking on 10/10; low_friction 0.871 / 0.467 (95 % / 94 %), fell 0 and 0, walking on 0/10. The fresh Adam's 2 M from the same run walked 0.987 / 0.525 (seed 7) and 0.997 / 0.530 (1000): the carried moments gained nothing over _keen_long (0.956 / 0.503) at the saved std. One run each. Not kept"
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
