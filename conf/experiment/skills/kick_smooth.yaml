# @package _global_
# Skill recipe: the shipped kick (skills/kick_steady's result, policy:kick: 1.60-1.66 m/s, 100/100
# accurate, but 14 falls in 100 attempts) trained on with the two changes that cut the thesis-
# physics kick's falls from about 40 in 60 to 7 in 60: a privileged critic (the true torso
# velocity and sole contacts; the policy's inputs unchanged) and a four times heavier action-rate
# penalty (-0.01 -> -0.04); episodes of 4 s so the 2 s follow-through is inside every episode.
# From kick_steady_critic's slower kick the same steps gave 1.52-1.57 m/s and 6 falls in 60.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_smooth
  parent: skills/kick_steady
  init_from_parent: true
  change: "from kick_steady's result (the shipped kick): privileged critic, action rate -0.01 -> -0.04, 4 s episodes, 1.5 M frames"
  note: "1.5 M frames, 9.9 min beside one training (AMD EPYC, one thread each), from the shipped kick (init_from=policy:kick: its actor, a fresh privileged critic): eval seed 1000 1.67 m/s, 9/10 accurate, fell 2/10; seed 7 1.68, 9/10, fell 6/10; leg |da| 0.33-0.35 per step (the shipped kick: 0.13): rougher and falls more; not kept. The same two changes from kick_steady_critic's trained critic (skills/kick_critic_smooth) gave 6 falls in 60 at |da| 0.17"
  claim: ""
  changes: [task.episode_length_s, task.critic_observations, task.rewards.action_rate.weight, task.rewards.win.episode_length_s]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 1_500_000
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
    action_rate: {weight: -0.04}
  terminations:
    ball_in_goal: null
    too_far: null
