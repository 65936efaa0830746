# @package _global_
# Skill recipe: skills/kick_critic_smooth (the privileged-critic kick with action rate -0.04:
# 1.52-1.57 m/s, 58/60 accurate, 6 falls in 60) trained on with a fall costing twice as much
# (-300 -> -600), the value the thesis-physics critic kick (skills/kick_thesis_pd_critic) used.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_critic_steadier
  parent: skills/kick_critic_smooth
  init_from_parent: true
  change: "from kick_critic_smooth's result: fall -300 -> -600, 1 M frames"
  note: "1 M frames, 13.6 min beside three trainings (AMD EPYC, one thread each), from kick_critic_smooth's run: eval seed 1000 1.54 m/s, 10/10 accurate, fell 1/10; seed 7 1.53, 10/10, fell 1/10; seed 2 (40) 1.54, 36/40, fell 6/40; seed 3 (40) 1.52, 36/40, fell 3/40; leg |da| 0.18, 4.4-5.3 % saturated (the shipped kick on the same 100 attempts: 1.60-1.66 m/s, 100/100, 14 falls, |da| 0.13): 11 falls in 100 for 8 misses and a slower, rougher kick; not shipped"
  claim: ""
  changes: [task.rewards.fall.weight]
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
    fall: {weight: -600.0}
    action_rate: {weight: -0.04}
  terminations:
    ball_in_goal: null
    too_far: null
