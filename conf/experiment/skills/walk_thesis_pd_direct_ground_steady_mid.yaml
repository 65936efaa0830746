# @package _global_
# Skill recipe: the shipped drawn-ground thesis walk (walk_thesis_pd_direct_ground_steady, 0.85 m/s, holds
# slippery and soft ground) with its straight goal 4 m ahead instead of 2: the 8 m goal took its
# sibling from 0.92 to 1.18 m/s and felled it 9/10 on soft ground; does half the distance give
# 1.0 m/s with the footing kept?
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_mid
  parent: skills/walk_thesis_pd_direct_ground_steady
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady's result (its critic included): the straight goal 4 m ahead (was 2 m)"
  note: "2026-12-24 (fourteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 13.9 min with its evaluation beside one other training or evaluation (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_steady's seed-0 run (policy:walk_thesis_pd_ground's source). Seed 7: 0.926 m/s straight, 0.471 toward random goals, fell 0/10 and 0/10, walking on 0.985, fell 1/10; seed 1000: 0.931 / 0.463, fell 1 and 0; leg |da| 0.39, 10.1 % saturated; 13.1 touchdowns a second. Held out (seed 7, both inside the draws): low_friction 0.885 / 0.434 (96 % / 92 %), fell 0 and 0; soft_contacts 1.102 / 0.492 (119 % / 104 %), fell 4 and 0, walking on 10/10 fell. 0.07 m/s faster than its parent and three soft-ground falls more: on soft ground this walk runs 19 % faster than on the nominal floor and falls, as its faster siblings do. Not shipped"
  claim: ""
  changes: [task.params.distance]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
algo:
  symmetry_coef: 0.0  # no mirror loss, as the parent
  gamma: 0.98  # a shorter horizon, as walk_thesis_pd_symmetric_short
frames: 2_000_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness, for the critic only
  params:
    goal_mode: mixed
    fixed_share: 0.5
    distance: 4.0  # the straight goal 4 m ahead: half way to walk_thesis_pd_direct_ground_far_steady's 8 m
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
