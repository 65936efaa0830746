# @package _global_
# Skill recipe: skills/kick_steady_critic (a privileged critic: falls 0/10 on seeds 1000 and 7,
# 3/40 on seed 2, but 1.36-1.46 m/s and 9-10/10 accurate) trained on with the action-rate penalty
# four times as heavy (-0.01 -> -0.04) and everything else as it was (the ball's speed paid up to
# 1.8 m/s): in the thesis physics the same step (skills/kick_thesis_pd_smooth) made the critic
# kick smoother, faster and steadier.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_critic_smooth
  parent: skills/kick_steady_critic
  init_from_parent: true
  change: "from kick_steady_critic's result: action rate -0.01 -> -0.04, 1 M frames"
  note: "1 M frames, 3.9 min alone on both cores (AMD EPYC), from kick_steady_critic's run: eval seed 1000 1.57 m/s, 10/10 accurate, fell 1/10 (the target met); seed 7 1.52, 9/10, fell 2/10; seed 2 (40) 1.55, 39/40, fell 3/40; leg |da| 0.16-0.17, 1.3-1.6 % saturated (the shipped kick: seed 1000 1.60, 10/10, 0/10; seed 7 1.66, 10/10, 4/10; seed 2 1.60, 40/40, 4/40; |da| 0.13): falls 6 in 60 against 14 in 100, within the noise of so few attempts, for a slower, rougher kick; not shipped"
  claim: ""
  changes: [frames, init_from, task.rewards.action_rate.weight]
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
    action_rate: {weight: -0.04}
  terminations:
    ball_in_goal: null
    too_far: null
