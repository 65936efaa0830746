# @package _global_
# Skill recipe: skills/kick_steady (the shipped kick's recipe) with the policy's std reset to 0.1
# at the start (the shipped kick explores with std ~0.27 before the tanh, 0.27 rad of joint target
# at action scale 1, drawn anew each 1/120 s step). bezlab-eval runs the policy deterministically
# (its mean) and the kick falls after 14 of 100 attempts: with less noise in training, the fall
# penalty acts on attempts closer to the ones measured.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_calm
  parent: skills/kick_steady
  init_from_parent: false
  change: "kick_steady with the policy's std reset to 0.1 (algo.init_from_std)"
  note: "1.5 M frames, 9.8 min beside one training (AMD EPYC, one thread each), from policy:kick: eval seed 1000 1.44 m/s, 1/10 accurate, fell 5/10, leg |da| 0.19 (kick_steady run a second time from its own result, the same recipe with the saved std ~0.27: 1.69 m/s, 9/10, fell 3/10): the episode return fell from ~500 to ~250 over the run, KL 0.02-0.03 against the 0.008 target; not kept. Run again 2026-12-21, policy:kick now shipping with the critic fitted to it (1.5 M frames, 20.1 min beside one training, both on two threads): the episode return rose from -141 (the first batches, std 0.1) to ~400 by 0.2 M frames and sank to ~290 by the end; its own evaluation (seed 1000) 1.55 m/s, 9/10 accurate, fell 10/10, leg |da| 0.11, 1.1 % saturated: the fitted critic does not save it; not kept"
  claim: ""
  changes: [init_from, algo.init_from_std]
init_from: policy:kick_steady  # the kick shipped as policy:kick 2026-12-15 to 2026-12-21
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
  init_from_std: 0.1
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
