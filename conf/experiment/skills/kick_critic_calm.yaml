# @package _global_
# Skill recipe: skills/kick_critic_steadier (fall -600, a critic reading the true velocity and
# the sole contacts: 1.52-1.54 m/s, 92/100 accurate, 11/100 falls) trained on from its run, its
# critic included, with the policy's std reset to 0.1 (algo.init_from_std). From the shipped kick
# under a fresh critic the same reset broke the kick (skills/kick_calm); from the thesis-physics
# walk it won back what the fresh critic cost (skills/walk_thesis_pd_calm).
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_critic_calm
  parent: skills/kick_critic_steadier
  init_from_parent: true
  change: "from kick_critic_steadier's result: the policy's std reset to 0.1 (algo.init_from_std), 1 M frames"
  note: "1 M frames, 9.7 min beside two trainings (AMD EPYC, one thread each), from kick_critic_steadier's run (its critic included): eval seed 1000 1.44 m/s, 8/10 accurate, fell 2/10, leg |da| 0.15 (kick_critic_steadier there: 1.54, 10/10, fell 1/10): slower, less accurate, no steadier; not kept. A calmer fine-tune does not help the kick, under a fresh critic or its own"
  claim: ""
  changes: [algo.init_from_std]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
  init_from_std: 0.1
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
