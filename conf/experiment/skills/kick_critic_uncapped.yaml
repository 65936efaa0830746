# @package _global_
# Skill recipe: skills/kick_steady_critic (the privileged critic took the falls to 0/10 on seeds
# 1000 and 7 and 3/40 on seed 2, at 1.36-1.46 m/s and 9-10/10 accurate) trained on with the
# ball's speed paid without a cap (1.8 m/s before; the shipped kick, 1.66 m/s, had none).
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_critic_uncapped
  parent: skills/kick_steady_critic
  init_from_parent: true
  change: "from kick_steady_critic's result: the ball's speed paid without the 1.8 m/s cap, 1 M frames"
  note: "1 M frames, 6.2 min beside one training (AMD EPYC, 1 thread each): eval seed 1000 1.09 m/s, 1/10 accurate, fell 0/10: the uncapped ball speed pulled the kick off its aim; not kept"
  claim: ""
  changes: [frames, init_from, task.rewards.ball_velocity_forward.max_speed]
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
    ball_velocity_forward: {weight: 3.0, min_speed: 0.0, max_speed: null}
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
