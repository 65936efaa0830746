# @package _global_
# Skill recipe: kick_from_thesis_pd_tired_worn_ground (policy:kick on tired, worn servos and soft,
# slippery ground, 4 M frames: 6/10 falls on tired servos and soft ground) with the servos' recent
# position errors in the observation (servo_error_history; policy:kick's actor and critic widened
# for them at zero weight, so the run starts from its kick and its critic exactly). The sensing
# twin changed the critic too and lost the aim: this is the observation alone.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /randomization: tired_worn_ground
  - _self_

experiment:
  name: skills/kick_from_thesis_pd_tired_worn_ground_history
  parent: skills/kick_from_thesis_pd_tired_worn_ground
  init_from_parent: false
  change: "kick_from_thesis_pd_tired_worn_ground with the servo error history observed"
  note: "2026-12-23, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 4.0 M frames, 15.2 min alone on both cores with its evaluation (/usr/bin/time), seed 0, from policy:kick widened for the new term (its critic kept); evaluated without its randomisation. Seed 7: 0.87 m/s, 5/10 accurate, fell 5/10; seed 1000: 0.84, 6/10, fell 5/10; leg |da| 0.133. Held out (seed 7): strict_servo 0.77, 7/10, fell 7/10; low_friction 1.07, 9/10, fell 1/10; soft_contacts 0.90, 7/10, fell 3/10. Training episodes fell 22-63 % of the time over the run (term_rate/fall, 36 % at the end), as without the history; the kick lost half its speed: not kept"
  claim: ""
  changes: [task.observations.servo_error_history]
init_from: policy:kick  # kick_from_thesis_pd_steady's result
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 4_000_000
task:
  episode_length_s: 5.5
  observations:
    servo_error_history: {steps: 3, scale: 0.05}
  critic_observations:
    lin_vel: {}
    foot_contacts: {}
  rewards:
    velocity_to_ball: {weight: 1.0, max_speed: 0.5, until_kicked: 0.05}
    ball_velocity_forward: {weight: 3.0, min_speed: 0.0, max_speed: 1.8}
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
