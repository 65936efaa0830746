# @package _global_
# Skill recipe: skills/kick_thesis_pd_critic (a privileged critic: 1.83-1.97 m/s, 55/60 accurate,
# 15 falls in 60, but its legs' actions change 0.16 per control step, twice the shipped kick's)
# trained on with the action-rate penalty four times as heavy (-0.05 -> -0.2) and the ball's
# speed paid up to 1.5 m/s as before: smoother, and a slower swing that should fall less.
# Target (issue 12): >= 1.3 m/s, >= 9/10 accurate, fell <= 2/10.
defaults:
  - override /task: kick
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/kick_thesis_pd_smooth
  parent: skills/kick_thesis_pd_critic
  init_from_parent: true
  change: "from kick_thesis_pd_critic's result: action rate -0.05 -> -0.2, 1 M frames"
  note: "1 M frames, 7.5 min alone on both cores (AMD EPYC), from kick_thesis_pd_critic's run: eval seed 1000 2.02 m/s, 10/10 accurate, fell 2/10; seed 7 2.18, 10/10, fell 3/10; seed 2 (40) 2.15, 40/40, fell 2/40; leg |da| 0.11-0.13 per step, 8.7-9.9 % saturated (kick_thesis_pd_critic: 1.83-1.97, 55/60, 15/60 falls, |da| 0.16; the kick shipped before: seed 7 1.55, 10/10, 8/10; seed 2 1.52, 39/40, 27/40, |da| 0.08-0.09): shipped as policy:kick_thesis_pd on 2026-12-18 (falls 7 in 60, one over the target on seed 7), replaced on 2026-12-19 by skills/kick_thesis_pd_smoother's result"
  claim: ""
  changes: [frames, task.rewards.action_rate.weight]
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
    ball_velocity_forward: {weight: 3.0, min_speed: 0.0, max_speed: 1.5}
    win: {weight: 0.2, bonus: 100.0, time_scaled: false}
    velocity_after_kick: {weight: -0.5, distance: 0.1}
    height_after_kick: {weight: -5.0, target: 0.32, distance: 0.1}
    alive: {weight: 0.3}
    upright: {weight: 0.2}
    fall: {weight: -600.0}
    action_rate: {weight: -0.2}
  terminations:
    ball_in_goal: null
    too_far: null
