# @package _global_
# Skill recipe: walk_thesis_pd_symmetric_far_steady's change (the straight goal 8 m ahead, falls ten times
# as dear), which took policy:walk_thesis_pd from 1.03 to 1.15 m/s with no fall walking on, on the thesis
# walk learnt on the widening drawn ground without the mirror loss, sped up and on a shorter horizon
# (0.92 m/s, three straight falls on soft ground).
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_far_steady
  parent: skills/walk_thesis_pd_direct_ground_short
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_short's result (its critic included): the straight goal 8 m ahead, fall -30 -> -300, 2 M frames"
  note: "2026-12-24, AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 9.7 min with its evaluation beside one or two trainings (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_short's seed-0 run (init_from=its checkpoint); the chain from scratch 10 M frames in four stages, 23.6 + 10.2 + 7.7 + 9.7 = 51.2 min here beside other trainings. Seed 7: 1.184 m/s straight, 0.494 toward random goals, fell 0/10 and 0/10, walking on for the whole episode 1.230, fell 0/10; seed 1000: 1.188 / 0.502, fell 0, 0 and 0; leg |da| 0.35, 19 % saturated; 11.4 touchdowns a second, 24 % on both feet, 9 % in flight. Held out (seed 7, both inside the draws): low_friction 1.098 / 0.450 (93 % / 91 %), fell 1 and 0, walking on 1/10; soft_contacts 1.172 / 0.462 (99 % / 94 %), fell 9/10 and 0/10, walking on 10/10. The fastest thesis-physics walk yet straight, and it walks on without falling, but on soft ground it falls as policy:walk_thesis_pd does (10/10): faster, these drawn-ground walks fall more there (0.78 m/s 0/10, 0.92 3/10, 1.18 9/10); rougher than the 14 % saturated reference; toward random goals under 0.55. Not shipped The chain trained again with seed 1 (`bezlab-train -m +experiment/skills=walk_thesis_pd_direct_ground_far_steady seed=1 sim.nthread=1 update_threads=1`, algo.loc_bound=5, the default since; 63.4 min wall-clock for the four stages beside one to three other jobs): seed 7 0.886 / 0.378 m/s, fell 7/10 and 0/10; seed 1000 0.889 / 0.394, fell 8 and 0; 19 % saturated; low_friction fell 8/10, soft_contacts 6/10: the recipe does not reproduce across training seeds (its first stage did: 0.68 m/s, the held-out target met)"
  claim: ""
  changes: [task.params.distance, task.rewards.fall.weight, frames]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 0.0  # no mirror loss, as the parent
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
  terminations:
    goal_reached: {time_out: true}
