# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m (1.003 / 0.531 m/s
# over 2 m on seed 7, walking on 7/10, two straight falls on soft ground) with falls at -1200
# instead of -300, as _keen_long_more_carefuller (4 M frames: 0.965 / 0.534, walking on 1/10, both
# held-out floors within item 4): does the one-stage walk keep its speed and find that footing?
# physics=soft_contacts is one of its two training floors; low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m_carefuller
  parent: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m
  init_from_parent: false
  change: "walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m with falls at -1200 (from -300)"
  note: "2026-12-25 (eighteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, one thread each beside one other training, the CI suite and evaluations (sim.nthread=1 update_threads=1; /usr/bin/time). 3.0 M frames, seed 0: 31.6 min with its evaluation (31.1 of training; slowed by the CI run beside it), from policy:walk_thesis_pd_ground. Nominal floor, the 2 m attempt: seed 7 0.891 m/s straight, 0.452 toward random goals, fell 0/10 and 0/10, walking on 1.152, fell 0/10; seed 1000 0.884 / 0.465, fell 0 and 1, walking on 1.132, 2/10; leg |da| 0.41, 12.7 % saturated. Held out (seed 7): soft ground 0.776 / 0.487 (87 % / 108 %), fell 2 and 0 (two extra straight falls: over item 4), walking on 9/10; low_friction 0.819 / 0.389 (92 % / 86 %), fell 0 and 0, walking on 2/10. Training seed 1 (32.0 min): seed 7 0.923 / 0.501, fell 0 and 0, walking on 1.251, 2/10; seed 1001 0.928 / 0.512, fell 0 and 1, walking on 1.232, 1/10; leg |da| 0.38, 12.0 % saturated; soft ground 0.968 / 0.475 (105 % / 95 %), fell 0 and 1, walking on 9/10; low_friction 0.826 / 0.443 (89 % / 88 %), fell 0 and 1, walking on 2/10. Dearer falls buy walking on (0-2/10 nominal, from 4-7 for _3m) and cost 0.04-0.11 m/s straight and 0.03-0.09 toward random goals within 3 M frames; soft ground still fells walking on 9/10. Not kept"
  claim: ""
  changes: [task.rewards.fall]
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
    velocity_forward: {weight: 12.0, max_speed: 1.5}  # three times _two_floors' pay, up to 1.5 m/s
    overspeed: {weight: -24.0, max_speed: 1.5}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -1200.0}  # about 67 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
