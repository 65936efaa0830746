# @package _global_
# Skill recipe: the shipped kick (skills/kick_steady's result, policy:kick: 1.60-1.66 m/s,
# 100/100 accurate, 14 falls in 100, leg |da| 0.13) trained on with a four times heavier
# action-rate penalty (-0.01 -> -0.04) and nothing else changed. In the thesis physics two such
# steps took the kick from 15 falls in 60 to 3 at the same ball speed; in the default servos the
# privileged critic, the other half of that path, slowed the kick (skills/kick_critic,
# kick_steady_critic), so this tries the smoothing alone.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_steady_smooth
  parent: skills/kick_steady
  init_from_parent: true
  change: "from kick_steady's result (the shipped kick): action rate -0.01 -> -0.04, 1.5 M frames"
  note: "1.5 M frames, 19.2 min beside two or three trainings (AMD EPYC, one thread each), from the shipped kick (init_from=policy:kick: its actor, a fresh critic): eval seed 1000 1.64 m/s, 10/10 accurate, fell 4/10; seed 7 1.47, 6/10, fell 6/10; leg |da| 0.18 (the shipped kick: 0.13; the penalty is the squared change of all 18 actions, and the heavier weight did not make the legs' mean change smaller): worse on every count; not kept"
  claim: ""
  changes: [task.rewards.action_rate.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 1_500_000
task:
  episode_length_s: 3.0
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
