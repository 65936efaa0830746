# @package _global_
# Skill recipe: skills/kick_critic_steadiest_clipped (a fall at -1200, actor and critic clipped
# apart: 3 falls in 60 attempts, the fewest in the default servos, but the ball at 1.28-1.30 m/s)
# trained on with the ball's speed paid twice as much (weight 3 -> 6, still capped at 1.8 m/s):
# having learnt to stay up, the kick may now buy back its speed.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_critic_steady_fast
  parent: skills/kick_critic_steadiest_clipped
  init_from_parent: true
  change: "from kick_critic_steadiest_clipped's result: ball_velocity_forward weight 3 -> 6, 1 M frames"
  note: "1 M frames, 7.4 min beside two trainings (AMD EPYC, one thread each), from kick_critic_steadiest_clipped's run: eval seed 1000 1.27 m/s, 9/10 accurate, fell 1/10; seed 7 1.36, 10/10, fell 0/10; leg |da| 0.14 (its parent: 1.28-1.30, 10/10, 0/10, |da| 0.19): smoother, no faster; not shipped"
  claim: ""
  changes: [task.rewards.ball_velocity_forward.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
  clip_grad: per_network
frames: 1_000_000
task:
  episode_length_s: 4.0
  critic_observations:
    lin_vel: {}
    foot_contacts: {}
  rewards:
    velocity_to_ball: {weight: 1.0, max_speed: 0.5, until_kicked: 0.05}
    ball_velocity_forward: {weight: 6.0, min_speed: 0.0, max_speed: 1.8}
    win: {weight: 0.2, bonus: 100.0, time_scaled: false}
    velocity_after_kick: {weight: -0.5, distance: 0.1}
    height_after_kick: {weight: -5.0, target: 0.32, distance: 0.1}
    alive: {weight: 0.3}
    upright: {weight: 0.2}
    fall: {weight: -1200.0}
    action_rate: {weight: -0.04}
  terminations:
    ball_in_goal: null
    too_far: null
