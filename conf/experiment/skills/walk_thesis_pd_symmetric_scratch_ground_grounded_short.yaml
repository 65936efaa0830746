# @package _global_
# Skill recipe: the next step of policy:walk_thesis_pd's chain (walk_thesis_pd_symmetric_short's change,
# the discount 0.99 -> 0.98) on a thesis walk learnt on the widening drawn ground, then sped up.
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_scratch_ground_grounded_short
  parent: skills/walk_thesis_pd_symmetric_scratch_ground_grounded_fast
  init_from_parent: true
  change: "from walk_thesis_pd_symmetric_scratch_ground_grounded_fast's result (its critic included): gamma 0.99 -> 0.98, 1.5 M frames"
  note: "2026-12-24, AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 1.5 M frames, 8.9 min with its evaluation beside one training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_symmetric_scratch_ground_grounded_fast's seed-0 run (init_from=its checkpoint). Seed 7: 0.799 m/s straight, 0.408 toward random goals, fell 0/10 and 0/10, walking on 0.924, fell 0/10; seed 1000: 0.813 / 0.462, fell 0 and 1; 15 touchdowns a second, 36 % on both feet, 0.8 % in flight. Held out (seed 7, both inside the draws): low_friction 0.761 / 0.401 (95 % / 98 %), fell 0 and 0; soft_contacts 0.948 / 0.449 (119 % / 110 %), fell 3 and 0 (walking on 10/10): 0.07 m/s faster than its parent, three straight falls on soft ground (the held-out target missed by two falls)"
  claim: ""
  changes: [algo.gamma, frames]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
  gamma: 0.98  # a shorter horizon, as walk_thesis_pd_symmetric_short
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
    airborne: {weight: -4.0}  # both feet off the floor, per control step
  terminations:
    goal_reached: {time_out: true}
