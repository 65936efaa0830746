# @package _global_
# Skill recipe: walk_thesis_pd_direct_ground_far_soft (the 1.18 m/s walk on softer draws: 1.13 m/s, soft
# ground 6/10 falls from 9) with its velocity reward capped at 1.1 m/s, far_capped's change (which alone
# took the same parent to 1.07 m/s and 4/10 soft falls): the two together.
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_far_soft_capped
  parent: skills/walk_thesis_pd_direct_ground_far_soft
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_far_soft's result (its critic included): velocity reward capped at 1.1 m/s (was 1.5)"
  note: "2026-12-24 (fourteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 15.6 min with its evaluation beside one other training or evaluation (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_far_soft's seed-0 run. Seed 7: 1.045 m/s straight, 0.412 toward random goals, fell 0/10 and 0/10, walking on 1.081, fell 1/10; seed 1000: 1.061 / 0.430, fell 0 and 0; leg |da| 0.39, 13.0 % saturated; 12.4 touchdowns a second. Held out (seed 7, both inside the draws): low_friction 1.056 / 0.396 (101 % / 96 %), fell 2 and 0; soft_contacts 1.179 / 0.390 (113 % / 95 %), fell 7 and 0, walking on 10/10 fell. The two changes together did worse on soft ground than the cap alone (far_capped, 4/10): at 10 attempts a difference of three falls is within the spread of one run to the next. Not shipped"
  claim: ""
  changes: [task.rewards.velocity_forward.max_speed]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.1  # one reset in ten keeps the nominal physics, the rest draw
  contact_time: {dist: uniform, low: 1.0, high: 3.5}  # softer than the parent's 0.8-3.0: soft_contacts' 2.5x is no longer at the edge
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
    distance: 8.0
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.1}  # speed past 1.1 m/s earns nothing, as walk_thesis_pd_direct_ground_far_capped
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
