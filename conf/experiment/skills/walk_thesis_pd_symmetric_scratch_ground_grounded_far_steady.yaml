# @package _global_
# Skill recipe: walk_thesis_pd_symmetric_far_steady's change (the straight goal 8 m ahead, falls ten times
# as dear) on the thesis walk learnt on the widening drawn ground with the mirror loss and flight
# charged, sped up and on a shorter horizon (0.80 m/s, a foot always down, three straight falls on soft ground).
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_scratch_ground_grounded_far_steady
  parent: skills/walk_thesis_pd_symmetric_scratch_ground_grounded_short
  init_from_parent: true
  change: "from walk_thesis_pd_symmetric_scratch_ground_grounded_short's result (its critic included): the straight goal 8 m ahead, fall -30 -> -300, 2 M frames; algo.loc_bound null -> 5 (the default since 2026-12-24; its parent trained unbounded)"
  note: "2026-12-24, AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 16.6 min with its evaluation beside two trainings (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_symmetric_scratch_ground_grounded_short's seed-0 run (init_from=its checkpoint), with algo.loc_bound=5 (the default since): without it (the run's first try) the policy's pre-tanh means went to |loc| 34-45 and the KL sat at 0.9-1.6 per update at the 1e-5 learning-rate floor (138 of 253 updates over 0.1), stopped at 1 M frames; bounded, 1 update in 489 over 0.1. Seed 7: 1.092 m/s straight, 0.424 toward random goals, fell 0/10 and 0/10, walking on 1.131, fell 0/10; seed 1000: 1.069 / 0.470, fell 2 and 0; leg |da| 0.42, 6.6 % saturated; 13.4 touchdowns a second, 20 % on both feet, 2.2 % in flight. Held out (seed 7, both inside the draws): low_friction 1.056 / 0.388 (97 % / 92 %), fell 0 and 0, walking on 0/10; soft_contacts 1.272 / 0.400 (116 % / 94 %), fell 10/10 and 2/10, walking on 10/10. Over 1.0 m/s straight with a foot down, but like every thesis walk over 1 m/s it falls on soft ground; toward random goals 0.42-0.47. Not kept"
  claim: ""
  changes: [task.params.distance, task.rewards.fall.weight, frames, algo.loc_bound]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
algo:
  symmetry_coef: 1.0
  gamma: 0.98  # a shorter horizon, as walk_thesis_pd_symmetric_short
frames: 2_000_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness, for the critic only
  params:
    goal_mode: mixed
    fixed_share: 0.5
    distance: 8.0
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
    airborne: {weight: -4.0}  # both feet off the floor, per control step
  terminations:
    goal_reached: {time_out: true}
