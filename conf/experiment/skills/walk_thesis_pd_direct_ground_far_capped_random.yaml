# @package _global_
# Skill recipe: walk_thesis_pd_direct_ground_far_capped (1.07 m/s straight but 0.38 toward random goals,
# under item 3's 0.55) trained with three random goals in four episodes instead of one in two: does
# the turning walk catch up with the straight one on this drawn ground?
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_far_capped_random
  parent: skills/walk_thesis_pd_direct_ground_far_capped
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_far_capped's result (its critic included): random goals in 3 episodes of 4 (fixed_share 0.5 -> 0.25)"
  note: "2026-12-24 (fourteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 16.3 min with its evaluation beside one or two other jobs (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_far_capped's seed-0 run. Seed 7: 1.081 m/s straight, 0.408 toward random goals, fell 0/10 and 0/10, walking on 1.109, fell 0/10; seed 1000: 1.100 / 0.441, fell 0 and 0; leg |da| 0.34, 15.3 % saturated; 11.4 touchdowns a second. Held out (seed 7, both inside the draws): low_friction 1.017 / 0.326 (94 % / 80 %), fell 3 and 1; soft_contacts 1.062 / 0.375 (98 % / 92 %), fell 6 and 1, walking on 8/10 fell. Three random goals in four did not raise the random-goal speed (0.41-0.44, the parent's 0.38-0.45) and cost footing held out: not shipped"
  claim: ""
  changes: [task.params.fixed_share]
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
    fixed_share: 0.25  # three episodes in four walk to a random goal (was one in two)
    distance: 8.0
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.1}  # speed past 1.1 m/s earns nothing: spend it on footing
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
