# @package _global_
# Skill recipe: kick_steady's rewards (the shipped kick) plus a pull back to the ready pose once
# the ball has moved (posture_after_kick -0.5 per rad of joint distance): the falls of the shipped
# kick (14 in 100 attempts) come in the follow-through, when the kicking leg is still out; a
# robot that brings its leg back under it stands on two feet again.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_settle
  parent: skills/kick_steady
  init_from_parent: false
  change: "from the shipped kick: kick_steady's rewards and posture_after_kick -0.5"
  note: "1.5 M frames, 7.1 min beside one training and a helper: eval seed 1000 1.64 m/s, 10/10 accurate, fell 8/10 (the shipped kick there: 1.60, 10/10, fell 0/10): pulling the joints back to the ready pose after the kick made it fall; not kept"
  claim: ""
  changes: [init_from, task.rewards]
init_from: policy:kick_steady  # the kick shipped as policy:kick 2026-12-15 to 2026-12-21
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
    posture_after_kick: {weight: -0.5, distance: 0.1}
    alive: {weight: 0.3}
    upright: {weight: 0.2}
    fall: {weight: -300.0}
    action_rate: {weight: -0.01}
  terminations:
    ball_in_goal: null
    too_far: null
