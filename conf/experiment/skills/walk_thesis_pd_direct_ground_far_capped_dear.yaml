# @package _global_
# Skill recipe: walk_thesis_pd_direct_ground_far_capped (1.07 m/s, soft ground 4/10 falls, the best footing
# of the walks over 1.0 m/s) with falls 3.3 times dearer (-300 -> -1000, as the thesis kicks' -1000).
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_far_capped_dear
  parent: skills/walk_thesis_pd_direct_ground_far_capped
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_far_capped's result (its critic included): fall -300 -> -1000"
  note: "2026-12-24 (fourteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 16.4 min with its evaluation beside one or two other jobs (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_far_capped's seed-0 run. Seed 7: 1.060 m/s straight, 0.355 toward random goals, fell 1/10 and 3/10, walking on 1.097, fell 2/10; seed 1000: 1.063 / 0.414, fell 0 and 1; leg |da| 0.38, 12.9 % saturated; 12.0 touchdowns a second. Held out (seed 7, both inside the draws): low_friction 0.964 / 0.372 (91 % / 105 %), fell 0 and 2; soft_contacts 1.080 / 0.357 (102 % / 101 %), fell 4 and 4, walking on 5/10 fell. Dearer falls did not buy footing: the nominal floor's random goals now fell it 3/10 and the soft ground as often as its parent. Not shipped"
  claim: ""
  changes: [task.rewards.fall.weight]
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
    distance: 8.0
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.1}  # speed past 1.1 m/s earns nothing: spend it on footing
    fall: {weight: -1000.0}  # about 230 steps of the capped velocity reward (was -300)
  terminations:
    goal_reached: {time_out: true}
