# @package _global_
# Skill recipe: kick_from_thesis_pd_tired_worn_ground (policy:kick on tired, worn servos and soft,
# slippery ground, 4 M frames: still 6/10 falls on tired servos and soft ground, a quarter of its
# training episodes falling to the end) with what it lacked to tell one draw from another: the
# servos' recent position errors in the policy's observation (servo_error_history, its inputs
# starting at zero weight) and the drawn factors in the critic's (critic_observations.physics, the
# critic fresh, 20 critic-only updates first). Evaluated with the randomisation off.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /randomization: tired_worn_ground
  - _self_

experiment:
  name: skills/kick_from_thesis_pd_tired_worn_ground_sensing
  parent: skills/kick_from_thesis_pd_tired_worn_ground
  init_from_parent: false
  change: "kick_from_thesis_pd_tired_worn_ground with the servo error history observed and the drawn physics in the critic"
  note: "2026-12-23, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 4.0 M frames, 16.6 min alone on both cores with its evaluation (/usr/bin/time), seed 0, from policy:kick widened for the new term, its critic fresh; evaluated without its randomisation. Seed 1000: 1.22 m/s, 4/10 accurate, fell 2/10; seed 7: 1.26, 1/10 accurate, fell 5/10; leg |da| 0.068. Held out (seed 7): strict_servo 1.15, 2/10, fell 1/10; soft_contacts 1.05, 5/10, fell 6/10. With the fresh critic the kick fell in 87-95 % of its training episodes for the first half of the run (term_rate/fall; 36 % at the end) and never won back its aim or speed: not kept. The observation and the critic changed together, so which of the two cost it is not separated"
  claim: ""
  changes: [algo.critic_warmup, task.observations.servo_error_history, task.critic_observations.physics]
init_from: policy:kick  # kick_from_thesis_pd_steady's result
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 20
frames: 4_000_000
task:
  episode_length_s: 5.5
  observations:
    servo_error_history: {steps: 3, scale: 0.05}
  critic_observations:
    lin_vel: {}
    foot_contacts: {}
    physics: {}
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
