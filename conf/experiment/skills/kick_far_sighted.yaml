# @package _global_
# Skill recipe: the shipped kick (skills/kick_steady's result, policy:kick: 1.60-1.66 m/s,
# 100/100 accurate, 14 falls in 100) trained on with a longer discount horizon: gamma 0.99 at the
# 120 Hz control rate looks about 0.8 s ahead (1 / (1 - gamma) = 100 steps), while the kick's
# falls come up to 2 s after contact; gamma 0.995 looks 1.7 s ahead. The fresh critic (a shipped
# policy has none) trains alone for 30 updates (120 k frames) before the actor moves: every run
# from policy:kick with 10 warm-up updates came out rougher (leg |da| 0.18-0.33 against 0.13).
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_far_sighted
  parent: skills/kick_steady
  init_from_parent: true
  change: "from kick_steady's result (the shipped kick): gamma 0.99 -> 0.995, 30 critic warm-up updates, 1.5 M frames"
  note: "1.5 M frames, 12.5 min beside one or two trainings (AMD EPYC, one thread each), from the shipped kick (init_from=policy:kick, a fresh critic): eval seed 1000 1.61 m/s, 7/10 accurate, fell 10/10; seed 7 1.65, 8/10, fell 10/10, leg |da| 0.16-0.17: the longer horizon made the falls certain; not kept"
  claim: ""
  changes: [algo.critic_warmup, algo.gamma]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 30
  gamma: 0.995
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
    action_rate: {weight: -0.01}
  terminations:
    ball_in_goal: null
    too_far: null
