# @package _global_
# Skill recipe: the kick in the thesis's physics (robot=thesis_pd: ideal PD drives, 2.5 N m on
# every joint; sim=thesis: a 60 Hz policy), started from the shipped default-servo kick
# (policy:kick: the observation is the same, only the physics and the control rate differ) with a
# fresh critic, on the rewards of skills/kick_steady (after-kick penalties, fall -300, the ball's
# speed paid up to 1.8 m/s) and a 5x action-rate penalty (a 60 Hz policy's steps are twice as
# large for the same motion).
# Target (issue 12): beat the thesis, >= 1.3 m/s, >= 9/10 accurate, fell <= 2/10 with the 2 s
# follow-through.
defaults:
  - override /task: kick
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/kick_thesis_pd
  parent: skills/kick
  init_from_parent: false
  change: "from the shipped kick, in robot=thesis_pd sim=thesis: follow-through penalties and fall -200 from the start"
  note: "v2 (this file, 3 M frames, 34.8 min beside one or two trainings and the CI; shipped as policy:kick_thesis_pd): eval seed 1000 1.60 m/s, 10/10 accurate, fell 5/10, action_delta 0.07; seed 7 1.55 m/s, 10/10, fell 8/10. v1 (fall -200, ball speed uncapped, action_rate -0.01, 1.5 M frames, 17.3 min beside two trainings): 2.31 m/s, 7/10 accurate, fell 10/10 at 0.8 s, action_delta 0.63 (eval seed 1000)"
  claim: ""
  changes: [algo.critic_warmup, curriculum.stages, frames, init_from, robot, sim, task.rewards]
init_from: policy:kick_steady  # the kick shipped as policy:kick 2026-12-15 to 2026-12-21
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 3_000_000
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
    action_rate: {weight: -0.05}
  terminations:
    ball_in_goal: null
    too_far: null
