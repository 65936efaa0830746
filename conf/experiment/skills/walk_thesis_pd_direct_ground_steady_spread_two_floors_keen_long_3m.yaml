# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long in one 3 M-frame stage
# instead of _keen_long + _keen_long_more's two 2 M stages (0.987 / 0.525 m/s over 2 m on seed 7,
# about 63 min from scratch): 48.9 min to the shipped walk and 3 M frames at the 2 M stage's 7.4 min
# alone is about 60 min (62.4 with the stage timed alone; the chain's 48.9 were partly timed beside
# other trainings: as one command from scratch, _3m_chained, 53.2). physics=soft_contacts is one of its two training
# floors; low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m
  parent: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long
  init_from_parent: false
  change: "walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long for 3 M frames in one stage"
  note: "2026-12-25 (eighteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, seed 0, one thread each beside one or two other trainings (sim.nthread=1 update_threads=1; /usr/bin/time). 3.0 M frames, 20.7 min with its evaluation (20.5 of training), from policy:walk_thesis_pd_ground: the chain from scratch estimated at about 60 min alone (48.9 + 3 M at the 2 M stage's 7.4 min alone), measured 62.4 (seed 3 below). Nominal floor, the 2 m attempt: seed 7 1.003 m/s straight, 0.531 toward random goals, fell 0/10 and 0/10, walking on 1.270, fell 7/10; seed 1000 0.991 / 0.555, fell 0 and 0, walking on 1.300, 7/10; leg |da| 0.43, 11.4 % saturated. Held out (seed 7): soft ground (a training floor) 1.068 / 0.547 (106 % / 103 %), fell 2 and 0 (two extra straight falls: over item 4), walking on 10/10; low_friction (outside the draws) 0.947 / 0.460 (94 % / 87 %), fell 0 and 1, walking on 10/10. One 3 M stage walks as the two 2 M stages did (_keen_long_more: 0.987 / 0.525 on seed 7, 0.997 / 0.530 on 1000) in three quarters of the frames: straight met on seed 7, random goals 0.019 short there and met on seed 1000; soft ground's straight falls and walking on are not. Training seed 1 (seed=1, 21.0 min beside one or two trainings): seed 7 0.962 / 0.516, fell 0 and 0, walking on 1.308, 5/10; seed 1001 0.979 / 0.565, fell 0 and 0, walking on 1.262, 5/10; leg |da| 0.43, 15.7 % saturated; soft ground 1.068 / 0.423 (111 % / 82 %), fell 1 and 2 (two extra toward random goals: over item 4), walking on 10/10; low_friction 0.913 / 0.472 (95 % / 91 %), fell 0 and 0, walking on 5/10. Across the two training seeds and two evaluation seeds: 0.96-1.00 m/s straight, 0.52-0.57 toward random goals, no fall in 80 nominal attempts; Training seed 2 (seed=2, 21.6 min beside one to three other trainings and evaluations): seed 7 0.967 / 0.510, fell 0 and 1, walking on 1.261, 4/10; seed 1002 0.965 / 0.594, fell 0 and 0, walking on 1.232, 5/10; leg |da| 0.38, 14.5 % saturated; soft ground 1.022 / 0.499 (106 % / 98 %), fell 0 and 0, walking on 10/10; low_friction 0.865 / 0.473 (89 % / 93 %), fell 0 and 0, walking on 4/10. Across three training seeds and two evaluation seeds each: 0.96-1.00 m/s straight, 0.51-0.59 toward random goals, one fall in 120 nominal attempts; no training seed meets 1.0 m/s straight on both evaluation seeds, nor both targets on one. Training seed 3, timed alone on both cores (seed=3, default threads, nothing else running): 13.3 min of training, 13.5 with its evaluation and recording, so the chain from scratch is 48.9 + 13.5 = 62.4 min, over item 3's 60 (2026-12-25, nineteenth session: the chain's four stages timed alone take 40.5 min, the whole one command 53.2, _3m_chained); seed 7 0.972 / 0.512, fell 0 and 0, walking on 1.305, 8/10; seed 1003 0.949 / 0.515, fell 0 and 0, walking on 6/10; leg |da| 0.42, 11.7 % saturated (held out not measured). Not kept"
  claim: ""
  changes: [frames]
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
    fall: {weight: -300.0}  # about 17 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
