# @package _global_
# Skill recipe: the shipped kick (policy:kick, made by +experiment/skills=kick_steady from
# policy:kick of +experiment/skills=kick) fine-tuned gently on kick_steady's rewards with a fall
# costing -400 (-300): a third of the learning rate and half the KL target, so that the policy
# moves a little toward fewer falls without losing its kick (kick_steady run a second time at the
# default rate lost accuracy and fell more: 9/40 and 17/40).
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_steady_fine
  parent: skills/kick_steady
  init_from_parent: false
  change: "from the shipped kick: lr 3e-4 -> 1e-4, kl_target 0.008 -> 0.004, fall -300 -> -400"
  note: "1.5 M frames, 9.5 min beside one training and a helper: eval seed 1000 1.59 m/s, 8/10 accurate, fell 6/10 (the shipped kick there: 1.60, 10/10, fell 0/10): worse even at a third of the rate; not kept"
  claim: ""
  changes: [init_from, algo.lr, algo.kl_target, task.rewards]
init_from: policy:kick_steady  # the kick shipped as policy:kick 2026-12-15 to 2026-12-21
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
  lr: 1.0e-4
  kl_target: 0.004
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
    fall: {weight: -400.0}
    action_rate: {weight: -0.01}
  terminations:
    ball_in_goal: null
    too_far: null
