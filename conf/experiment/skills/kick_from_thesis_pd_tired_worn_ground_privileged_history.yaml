# @package _global_
# Skill recipe: kick_from_thesis_pd_tired_worn_ground_privileged (policy:kick on tired, worn servos
# and soft, slippery ground, the draws in its critic: 1.79 m/s, 10/10, fell 2/10; tired servos fell
# it 9/10 within 5.5 s, 1-3.5 s after the kick) with the servos' last three tracking errors in the
# policy's observation (kick_from_thesis_pd_tired_worn_ground_history's, there without the draws in
# the critic: the kick lost half its speed): the robot can feel tired servos while it recovers.
# Evaluated with the randomisation off. Every held-out profile lies inside the draws: say so
# beside their numbers.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /randomization: tired_worn_ground
  - _self_

experiment:
  name: skills/kick_from_thesis_pd_tired_worn_ground_privileged_history
  parent: skills/kick_from_thesis_pd_tired_worn_ground_privileged
  init_from_parent: false
  change: "kick_from_thesis_pd_tired_worn_ground_privileged with the servos' last three tracking errors in the policy's observation (widened from policy:kick's)"
  note: ""
  claim: ""
  changes: [task.observations.servo_error_history]
init_from: policy:kick  # kick_from_thesis_pd_steady's result
algo:
  critic_warmup: 10
frames: 4_000_000
task:
  episode_length_s: 5.5
  observations:
    servo_error_history: {steps: 3, scale: 0.05}  # what a tired servo shows: its target missed
  critic_observations:
    lin_vel: {}
    foot_contacts: {}
    physics: {}  # the episode's drawn factors; the critic widened for them, at zero weight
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
