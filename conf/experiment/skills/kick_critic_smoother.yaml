# @package _global_
# Skill recipe: skills/kick_critic_smooth (the privileged-critic kick with action rate -0.04:
# 1.52-1.57 m/s, 58/60 accurate, 6 falls in 60, leg |da| 0.16-0.17) trained on with the
# action-rate penalty two and a half times as heavy again (-0.04 -> -0.1): in the thesis physics
# the second such step (skills/kick_thesis_pd_smoother) halved the legs' |da| and the falls at
# the same ball speed.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_critic_smoother
  parent: skills/kick_critic_smooth
  init_from_parent: true
  change: "from kick_critic_smooth's result: action rate -0.04 -> -0.1, 1 M frames"
  note: "1 M frames, 13.3 min beside three trainings (AMD EPYC, one thread each), from kick_critic_smooth's run (retrained this session: seed 1000 1.57 m/s, 10/10, fell 1/10, as its note): the return rose to about 770, then fell from 650 to 113 over its last 250 k frames (KL 0.17-0.30); eval seed 1000 1.34 m/s, 0/10 accurate, fell 3/10, leg |da| 0.11: the heavier action-rate penalty broke the kick; not kept"
  claim: ""
  changes: [task.rewards.action_rate.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 1_000_000
task:
  episode_length_s: 4.0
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
    fall: {weight: -300.0}
    action_rate: {weight: -0.1}
  terminations:
    ball_in_goal: null
    too_far: null
