# @package _global_
# Skill recipe: kick_steady (the shipped kick trained on to stay up) with 4 s training episodes
# instead of 3 s. bezlab-eval's attempt runs until 2 s after the ball first moves; the ball moves
# about 1 s into an episode, so with 3 s episodes the last second of the follow-through was never
# trained on (a truncated episode bootstraps the critic's value, and a fall there cost nothing).
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_steady_long
  parent: skills/kick_steady
  init_from_parent: false
  change: "from the shipped kick: kick_steady's rewards with 4 s episodes (3 s before)"
  note: "1.5 M frames, 9.7 min beside one training and a helper: eval seed 1000 1.51 m/s, 9/10 accurate, fell 0/10; seed 7 1.36 m/s, 8/10, fell 3/10; seed 2 (40) 1.48 m/s, 33/40, fell 2/40: slower and less accurate than the shipped kick (seed 7 1.66, 10/10, 4/10; seed 2 1.60, 40/40, 4/40), not kept"
  claim: ""
  changes: [init_from, task.episode_length_s, task.rewards]
init_from: policy:kick_steady  # the kick shipped as policy:kick 2026-12-15 to 2026-12-21
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 1_500_000
task:
  episode_length_s: 4.0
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
