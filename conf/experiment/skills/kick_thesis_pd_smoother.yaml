# @package _global_
# Skill recipe: skills/kick_thesis_pd_smooth (shipped as policy:kick_thesis_pd: 2.02-2.18 m/s,
# 60/60 accurate, 7 falls in 60, but its legs' actions change 0.11-0.13 per control step against
# issue 12's 0.10 line) trained on with the action-rate penalty doubled again (-0.2 -> -0.4):
# the step before (-0.05 -> -0.2) made it smoother and steadier without losing speed.
# Target (issue 12): >= 1.3 m/s, >= 9/10 accurate, fell <= 2/10, leg |da| <= 0.10.
defaults:
  - override /task: kick
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/kick_thesis_pd_smoother
  parent: skills/kick_thesis_pd_smooth
  init_from_parent: true
  change: "from kick_thesis_pd_smooth's result: action rate -0.2 -> -0.4, 1 M frames"
  note: "1 M frames, 13.7 min beside one training (AMD EPYC, one thread each), from kick_thesis_pd_smooth's result (init_from=policy:kick_thesis_pd: its actor, a fresh privileged critic): eval seed 1000 2.21 m/s, 10/10 accurate, fell 2/10; seed 7 2.15, 10/10, fell 0/10; seed 2 (40) 2.17, 36/40, fell 1/40; leg |da| 0.070-0.073 per step, 10.8-12.3 % saturated (kick_thesis_pd_smooth: 2.02-2.18, 60/60, 7 falls in 60, |da| 0.11-0.13): every target met on the three seeds; shipped as policy:kick_thesis_pd (2026-12-19). Held out, seed 7: low_friction 1.86 m/s, 7/10, fell 8/10; soft_contacts 1.99, 6/10, fell 5/10. The chain timed alone on both cores with seed=3 (-m +experiment/skills=kick_thesis_pd_smoother seed=3, 2026-12-22, AMD EPYC; test runs took one core for about 4 min of its first stage): 7 M frames, 40.9 min wall-clock with the stages' evaluations (training 19.3 + 10.6 + 5.3 + 5.4 min), within the 60-min budget. It reproduces: eval seed 7 1.85 m/s, 10/10 accurate, fell 0/10; seed 1000 1.80, 10/10, fell 0/10; leg |da| 0.081-0.085, 7.7-7.9 % saturated. Held out (seed 7): low_friction 1.43 m/s, 8/10, fell 3/10; soft_contacts 1.72, 0/10, fell 10/10"
  claim: ""
  changes: [task.rewards.action_rate.weight]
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
    ball_velocity_forward: {weight: 3.0, min_speed: 0.0, max_speed: 1.5}
    win: {weight: 0.2, bonus: 100.0, time_scaled: false}
    velocity_after_kick: {weight: -0.5, distance: 0.1}
    height_after_kick: {weight: -5.0, target: 0.32, distance: 0.1}
    alive: {weight: 0.3}
    upright: {weight: 0.2}
    fall: {weight: -600.0}
    action_rate: {weight: -0.4}
  terminations:
    ball_in_goal: null
    too_far: null
