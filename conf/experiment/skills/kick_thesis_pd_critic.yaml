# @package _global_
# Skill recipe: skills/kick_thesis_pd_steady (kick_thesis_pd's result trained on to stay up, its
# rewards and 4 s episodes: 1.26-1.37 m/s, 8-10/10 accurate, fell 3-6/10; both start from that
# result, which shipped as policy:kick_thesis_pd until 2026-12-18) with an asymmetric critic: the value function
# reads the true torso velocity and the sole contacts beside the policy's observation (the
# policy's inputs do not change). In the default servos the same critic took kick_steady_long's
# falls from 3/10 to 0/10 on seed 7 (skills/kick_steady_critic).
# Target (issue 12): >= 1.3 m/s, >= 9/10 accurate, fell <= 2/10.
defaults:
  - override /task: kick
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/kick_thesis_pd_critic
  parent: skills/kick_thesis_pd
  init_from_parent: true
  change: "from kick_thesis_pd's result (the policy shipped until 2026-12-18): kick_thesis_pd_steady's rewards and 4 s episodes with a privileged critic (true torso velocity, sole contacts)"
  note: "2 M frames, 25.0 min beside one training (AMD EPYC, 1 thread each): eval seed 1000 1.88 m/s, 10/10 accurate, fell 0/10; seed 7 1.97, 10/10, fell 4/10; seed 2 (40) 1.83, 35/40, fell 11/40 (the shipped kick_thesis_pd: seed 7 1.55, 10/10, 8/10; seed 2 1.52, 39/40, 27/40; kick_thesis_pd_steady: seed 7 1.37, 10/10, 6/10): falls 15 in 60 instead of about 40, faster, 55/60 accurate, but rougher (leg |da| 0.16 per step against 0.08-0.09); not shipped itself: falls over 2/10 and smoothness above the 0.10 line; skills/kick_thesis_pd_smooth trained on from it ships"
  claim: ""
  changes: [frames, init_from, task.critic_observations, task.episode_length_s, task.rewards]
init_from: null  # the parent's result (init_from_parent): policy:kick_thesis_pd was it until 2026-12-18
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 2_000_000
task:
  episode_length_s: 4.0
  critic_observations:
    lin_vel: {}
    foot_contacts: {}
  rewards:
    velocity_to_ball: {weight: 1.0, max_speed: 0.5, until_kicked: 0.05}
    ball_velocity_forward: {weight: 3.0, min_speed: 0.0, max_speed: 1.5}
    win: {weight: 0.2, bonus: 100.0, time_scaled: false}
    velocity_after_kick: {weight: -0.5, distance: 0.1}
    height_after_kick: {weight: -5.0, target: 0.32, distance: 0.1}
    alive: {weight: 0.3}
    upright: {weight: 0.2}
    fall: {weight: -600.0}
    action_rate: {weight: -0.05}
  terminations:
    ball_in_goal: null
    too_far: null
