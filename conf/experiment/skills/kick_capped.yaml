# @package _global_
# Skill recipe: skills/kick_steady (the shipped kick's recipe) with the ball's speed paid only up
# to 1.6 m/s (1.8 before). The shipped kick's falls come from its hardest swings: of 40 attempts
# (seed 2) the 3 that fell, 0.8-1.1 s after contact, had kicked the ball at 1.72-1.81 m/s, the 37
# that stood at 1.59 on average. Paid no more above 1.6 (the 1.5 m/s target's margin), a harder
# swing earns nothing to set against the fall it risks.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_capped
  parent: skills/kick_steady
  init_from_parent: false
  change: "kick_steady with the ball's speed paid up to 1.6 m/s (1.8)"
  note: "1.5 M frames, 9.8 min beside one training (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from policy:kick: eval seed 1000 1.43 m/s, 5/10 accurate, fell 5/10, leg |da| 0.21 (policy:kick there: 1.60, 10/10, 0/10): paid less for the ball, the kick lost its aim and its balance together (the return fell from 530 to 200-350 over the run); not kept"
  claim: ""
  changes: [init_from, task.rewards.ball_velocity_forward.max_speed]
init_from: policy:kick_steady  # the kick shipped as policy:kick 2026-12-15 to 2026-12-21
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 1_500_000
task:
  episode_length_s: 3.0
  rewards:
    velocity_to_ball: {weight: 1.0, max_speed: 0.5, until_kicked: 0.05}
    ball_velocity_forward: {weight: 3.0, min_speed: 0.0, max_speed: 1.6}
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
