# @package _global_
# Skill recipe: the shipped kick (skills/kick_steady's result, policy:kick: 1.60-1.66 m/s,
# 100/100 accurate, 14 falls in 100) trained on with a privileged critic (the true torso velocity
# and sole contacts; the policy's inputs unchanged) and nothing else changed: kick_steady's 3 s
# episodes and rewards. With 4 s episodes the critic kick (skills/kick_steady_critic) fell 3 times
# in 60 but slowed to 1.36-1.46 m/s, as 4 s episodes alone had (skills/kick_steady_long).
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_critic
  parent: skills/kick_steady
  init_from_parent: true
  change: "from kick_steady's result (the shipped kick): a privileged critic, 1.5 M frames"
  note: "1.5 M frames, 10.7 min beside one training (AMD EPYC, one thread each), from the shipped kick (init_from=policy:kick: its actor, a fresh privileged critic): eval seed 1000 1.45 m/s, 10/10 accurate, fell 0/10; seed 7 1.28, 9/10, fell 2/10; leg |da| 0.21-0.22 (the shipped kick: 0.13): as with 4 s episodes (kick_steady_critic), the critic kick falls less but kicks slower; not kept"
  claim: ""
  changes: [task.critic_observations]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 1_500_000
task:
  episode_length_s: 3.0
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
    action_rate: {weight: -0.01}
  terminations:
    ball_in_goal: null
    too_far: null
