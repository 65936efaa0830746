# @package _global_
# Skill recipe: the last step of policy:walk_thesis_pd's chain (walk_thesis_pd_symmetric_narrow's change,
# the policy's std reset to 0.12) on the thesis walk learnt on the widening drawn ground without the
# mirror loss, sped up and on a shorter horizon.
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_narrow
  parent: skills/walk_thesis_pd_direct_ground_short
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_short's result (its critic included): the policy's std reset to 0.12, 1.5 M frames"
  note: "2026-12-24, AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 1.5 M frames, 6.5 min with its evaluation beside one or two trainings (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_short's seed-0 run (init_from=its checkpoint). Seed 7: 0.860 m/s straight, 0.466 toward random goals, fell 0/10 and 1/10, walking on 1.057, fell 7/10; seed 1000: 0.863 / 0.491, fell 1 and 0; leg |da| 0.32, 11 % saturated. Held out (seed 7, both inside the draws): low_friction 0.792 / 0.404 (92 % / 87 %), fell 1 and 1; soft_contacts 0.947 / 0.472 (110 % / 101 %), fell 2 and 0. Slower than its parent (0.916 / 0.502): the std reset that lifted policy:walk_thesis_pd's chain by 0.08 m/s took 0.05 off this one. Not kept"
  claim: ""
  changes: [algo.init_from_std]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 0.0  # no mirror loss, as the parent
  gamma: 0.98  # a shorter horizon, as walk_thesis_pd_symmetric_short
  init_from_std: 0.12  # explore less, as walk_thesis_pd_symmetric_narrow
frames: 1_500_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness, for the critic only
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
