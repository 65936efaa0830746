# @package _global_
# Skill recipe: walk_thesis_pd_direct_ground_far_capped (1.07 m/s straight, 0.38-0.45 toward random goals)
# with the mirror-symmetry loss switched on: policy:walk_thesis_pd, trained with it, turns to random
# goals at 0.55-0.67 m/s; learnt from scratch with the loss this walk hopped on both feet, but the
# finished walk alternates already: does the loss even out its turns?
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_far_capped_symmetric
  parent: skills/walk_thesis_pd_direct_ground_far_capped
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_far_capped's result (its critic included): the mirror-symmetry loss on (algo.symmetry_coef 0 -> 1)"
  note: "2026-12-24 (fourteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 18.9 min with its evaluation beside one or two other jobs (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_far_capped's seed-0 run. Seed 7: 1.075 m/s straight, 0.415 toward random goals, fell 1/10 and 2/10, walking on 1.107, fell 0/10; seed 1000: 1.084 / 0.471, fell 1 and 0; leg |da| 0.33, 10.4 % saturated; 11.9 touchdowns a second, 25 % on both feet (it kept alternating). Held out (seed 7, both inside the draws): low_friction 1.008 / 0.383 (94 % / 92 %), fell 0 and 1; soft_contacts 1.025 / 0.299 (95 % / 72 %), fell 8 and 3, walking on 9/10 fell. The mirror loss on the finished walk raised the random goals on seed 1000 only (0.47 from 0.45; seed 7 0.42 from 0.38) and cost four soft-ground falls: not shipped"
  claim: ""
  changes: [algo.symmetry_coef]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
algo:
  symmetry_coef: 1.0  # the mirror loss on (as walk_thesis_pd's chain): the mirrored state gets the mirrored action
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
    velocity_forward: {weight: 4.0, max_speed: 1.1}  # speed past 1.1 m/s earns nothing: spend it on footing
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
