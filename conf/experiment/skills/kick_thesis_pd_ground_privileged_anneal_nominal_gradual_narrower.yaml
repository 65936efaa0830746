# @package _global_
# Skill recipe: kick_thesis_pd_ground_privileged_anneal_nominal_gradual_narrow (the std 0.23 ->
# 0.12 took the held-out falls from 3 / 6 to 2 / 4 of 10, slippery / soft) exploring narrower
# still (std 0.08): does the trend go on?
# physics=low_friction and soft_contacts lie inside the final draws: say so beside their numbers.
# Target (issue 12): >= 1.3 m/s, >= 9/10 accurate, fell <= 2/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/kick_thesis_pd_ground_privileged_anneal_nominal_gradual_narrower
  parent: skills/kick_thesis_pd_ground_privileged_anneal_nominal_gradual_narrow
  init_from_parent: false
  change: "kick_thesis_pd_ground_privileged_anneal_nominal_gradual_narrow with the std reset to 0.08 (0.12)"
  note: "2026-12-24, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 3.0 M frames, 37.7 min with its evaluation beside one training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from policy:kick_thesis_pd under a fresh critic with the draws, its std reset to 0.08; evaluated without its randomisation. Seed 7: 2.10 m/s, 10/10 accurate, fell 0/10; seed 1000: 2.21, 8/10, fell 1/10; leg |da| 0.071-0.074, 13 % saturated. Held out (seed 7, both inside the final draws): low_friction 1.75 (83 %), 7/10, fell 9/10; soft_contacts 1.94 (92 %), 4/10, fell 8/10 (within 5 s 9/10). Its training episodes fell 12-15 % of the time while the ranges were narrow, 45-56 % over the last two thirds on the wide ones (_narrow: 24-35 %): exploring this little, the kick kept to the nominal floor's kick and did not learn the wide one; the trend from 0.23 to 0.12 does not go on; not kept"
  claim: ""
  changes: [algo.init_from_std]
curriculum:
  schedules:  # the ground's ranges widen from the nominal floor to the whole draw
    - {param: randomization.contact_time.high, start: 1.0, end: 3.0, frames: [0, 2_000_000]}
    - {param: randomization.friction.low, start: 1.0, end: 0.45, frames: [0, 2_000_000]}
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
init_from: policy:kick_thesis_pd  # the parent's start
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  init_from_std: 0.08  # policy:kick_thesis_pd saved 0.23; _narrow's 0.12 fell less
  lr_max: 3.0e-4  # the adaptive rate never above its start: a fine-tune moves by small steps
  lr_schedule: linear  # that ceiling falls to lr_min (1e-5) by the last frame
  critic_warmup: 10  # a fresh critic learns the policy's values before the policy moves
frames: 3_000_000
task:
  episode_length_s: 4.0
  critic_observations:
    lin_vel: {}
    foot_contacts: {}
    physics: {}  # the episode's drawn ground; the critic widened for it, at zero weight
  rewards:
    velocity_to_ball: {weight: 1.0, max_speed: 0.5, until_kicked: 0.05}
    ball_velocity_forward: {weight: 3.0, min_speed: 0.0, max_speed: 1.5}
    win: {weight: 0.2, bonus: 100.0, time_scaled: false}
    velocity_after_kick: {weight: -0.5, distance: 0.1}
    height_after_kick: {weight: -5.0, target: 0.32, distance: 0.1}
    alive: {weight: 0.3}
    upright: {weight: 0.2}
    fall: {weight: -1000.0}
    action_rate: {weight: -0.4}
  terminations:
    ball_in_goal: null
    too_far: null
