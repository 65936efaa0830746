# @package _global_
# Skill recipe: kick_thesis_pd_ground_privileged_slow (policy:kick_thesis_pd on randomised ground,
# the draws in a fresh critic, lr_max 3e-4: soft_contacts fell it 7/10, low_friction 3/10) with
# the three changes that took the default-servo kick's nominal falls away on every training seed
# (skills/kick_from_thesis_pd_tired_worn_ground_privileged_anneal_nominal): the ceiling annealed to
# lr_min, a quarter of the resets on the nominal physics, fall -1000; and 3 M frames (the
# default-servo fine-tunes had 4 M, the thesis kick's 1.5 M).
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.3 m/s, >= 9/10 accurate, fell <= 2/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/kick_thesis_pd_ground_privileged_anneal_nominal
  parent: skills/kick_thesis_pd_ground_privileged_slow
  init_from_parent: false
  change: "kick_thesis_pd_ground_privileged_slow with the ceiling annealed (algo.lr_schedule linear), a quarter of the resets on the nominal physics (randomization.nominal_share 0.25), fall -600 -> -1000, 3 M frames"
  note: "2026-12-24, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 3.0 M frames, 35.5 min with its evaluation beside one training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from policy:kick_thesis_pd under a fresh critic with the draws; evaluated without its randomisation. Seed 7: 1.73 m/s, 10/10 accurate, fell 0/10 (within 5 s 1/10); seed 1000: 1.56, 10/10, fell 1/10; leg |da| 0.073-0.075, 4.7 % saturated. Held out (seed 7, both inside its draws): low_friction 1.33 (77 %), 9/10, fell 1/10 (policy:kick_thesis_pd: 9/10; kick_thesis_pd_ground_privileged_slow: 3/10); soft_contacts 1.79 (103 %), 9/10, fell 8/10 (within 5 s 10/10; policy:kick_thesis_pd: 6/10), every fall 0.5-3.2 s after a kick at 0.05 s. Slippery ground nearly held (one fall, 3 % of the speed short), soft ground not at all; the training episodes fell 70-75 % of the time for the first 1.5 M frames, 43-55 % at the end: not kept"
  claim: ""
  changes: [algo.lr_schedule, randomization.nominal_share, task.rewards.fall.weight, frames]
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
init_from: policy:kick_thesis_pd  # the parent's start
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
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
