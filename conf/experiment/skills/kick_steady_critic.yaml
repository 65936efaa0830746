# @package _global_
# Skill recipe: skills/kick_steady_long (the shipped kick trained on with 4 s episodes and a fall
# costing -300: seed 1000 1.51 m/s, 9/10, fell 0/10; seed 7 1.36 m/s, 8/10, fell 3/10) with an
# asymmetric critic: the value function reads the true torso velocity and the sole contacts
# beside the policy's observation (the policy's inputs do not change). Falls come after contact,
# when the kicking leg lands; a critic that sees the feet and the body's true speed can tell
# the states that end in a fall from those that do not.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_steady_critic
  parent: skills/kick_steady_long
  init_from_parent: false
  change: "kick_steady_long with a privileged critic (true torso velocity, sole contacts)"
  note: "1.5 M frames, 8.4 min beside one training (AMD EPYC, 1 thread each): eval seed 1000 1.46 m/s, 10/10 accurate, fell 0/10; seed 7 1.36, 9/10, fell 0/10; seed 2 (40) 1.38, 36/40, fell 3/40 (kick_steady_long: seed 7 1.36, 8/10, 3/10; seed 2 1.48, 33/40, 2/40; the shipped kick: seed 7 1.66, 10/10, 4/10; seed 2 1.60, 40/40, 4/40): 3 falls in 60 instead of 8, but slower and less accurate; not shipped (>= 1.5 m/s and 10/10 not met)"
  claim: ""
  changes: [task.critic_observations]
init_from: policy:kick_steady  # the kick shipped as policy:kick 2026-12-15 to 2026-12-21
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
    action_rate: {weight: -0.01}
  terminations:
    ball_in_goal: null
    too_far: null
