# @package _global_
# Skill recipe: the shipped thesis-physics kick (policy:kick_thesis_pd: 1.55-1.60 m/s, 10/10
# accurate, but it fell 5-8 times in 10 after the kick) trained on to stay up: the ball's speed is
# paid only up to 1.5 m/s (the target is 1.3: a harder swing earns nothing), a fall costs -600
# instead of -300, and episodes last 4 s so that the whole 2 s follow-through is trained on.
# Target (issue 12): >= 1.3 m/s, >= 9/10 accurate, fell <= 2/10.
defaults:
  - override /task: kick
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/kick_thesis_pd_steady
  parent: skills/kick_thesis_pd
  init_from_parent: true
  change: "from kick_thesis_pd's result (the policy shipped until 2026-12-18): ball speed paid up to 1.5 m/s (1.8), fall -600 (-300), 4 s episodes (3 s)"
  note: "2 M frames, 20.8 min beside one or two trainings and a helper: eval seed 1000 1.26 m/s, 8/10 accurate, fell 3/10; seed 7 1.37 m/s, 10/10, fell 6/10 (the shipped kick_thesis_pd: seed 1000 1.60, 10/10, 5/10; seed 7 1.55, 10/10, 8/10): two falls fewer in 10 for 0.2-0.3 m/s; not shipped (falls still over 2/10)"
  claim: ""
  changes: [frames, init_from, task.episode_length_s, task.rewards]
init_from: null  # the parent's result (init_from_parent): policy:kick_thesis_pd was it until 2026-12-18
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 2_000_000
task:
  episode_length_s: 4.0
  rewards:
    velocity_to_ball: {weight: 1.0, max_speed: 0.5, until_kicked: 0.05}
    ball_velocity_forward: {weight: 3.0, min_speed: 0.0, max_speed: 1.5}
    win: {weight: 0.2, bonus: 100.0, time_scaled: false}
    velocity_after_kick: {weight: -0.5, distance: 0.1}
    height_after_kick: {weight: -5.0, target: 0.32, distance: 0.1}
    alive: {weight: 0.3}
    upright: {weight: 0.2}
    fall: {weight: -600.0}
    action_rate: {weight: -0.05}
  terminations:
    ball_in_goal: null
    too_far: null
