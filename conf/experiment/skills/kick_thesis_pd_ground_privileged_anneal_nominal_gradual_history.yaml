# @package _global_
# Skill recipe: kick_thesis_pd_ground_privileged_anneal_nominal_gradual (soft_contacts
# still fell it 6/10) with the servos' recent position errors in the policy's
# observation (servo_error_history, 4 control steps = 67 ms at 60 Hz): on a soft floor the feet
# sink and the servos lag, which the robot can measure; the oracle twin (the drawn floor itself
# observed) halved the kick's soft-ground falls. The actor widened at zero weight for the term.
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
  name: skills/kick_thesis_pd_ground_privileged_anneal_nominal_gradual_history
  parent: skills/kick_thesis_pd_ground_privileged_anneal_nominal_gradual
  init_from_parent: false
  change: "kick_thesis_pd_ground_privileged_anneal_nominal_gradual with the servo error history observed (4 steps, scale 0.05 rad)"
  note: "2026-12-24, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 3.0 M frames, 35.1 min beside one training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from policy:kick_thesis_pd, its actor widened for the history at zero weight, a fresh critic with the draws; evaluated without its randomisation. Seed 7: 1.89 m/s, 8/10 accurate, fell 4/10 (within 5 s 4/10); seed 1000: 1.82, 6/10, fell 4/10; leg |da| 0.069-0.075, 14 % saturated. Held out (seed 7, both inside the final draws): low_friction 1.69 (90 %), 8/10, fell 8/10; soft_contacts 1.67 (89 %), 0/10, fell 6/10 (within 5 s 10/10). The training episodes fell 40-74 % of the time (_gradual: 29-60 %): the history cost the kick its balance on the nominal floor and gained nothing on soft ground; not kept"
  claim: ""
  changes: [task.observations.servo_error_history]
curriculum:
  schedules:  # the ground's ranges widen from the nominal floor to the whole draw
    - {param: randomization.contact_time.high, start: 1.0, end: 3.0, frames: [0, 2_000_000]}
    - {param: randomization.friction.low, start: 1.0, end: 0.45, frames: [0, 2_000_000]}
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
  observations:
    servo_error_history: {steps: 4, scale: 0.05}  # the servos' lag, newest first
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
