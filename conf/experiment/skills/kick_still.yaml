# @package _global_
# Skill recipe: skills/kick_steady (the shipped kick's recipe) with the torso's turning paid
# against after the kick too (velocity_after_kick angular: |(v, omega)|, |v| before). The shipped
# kick's falls come 0.8-1.1 s after its hardest swings (3 of 40 on seed 2, at 1.72-1.81 m/s):
# the body tips over slowly after the ball has gone, and a fall that slow turns the torso long
# before it moves it.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_still
  parent: skills/kick_steady
  init_from_parent: false
  change: "kick_steady with the torso's angular velocity in the after-kick penalty (velocity_after_kick angular)"
  note: "1.5 M frames, 10.0 min beside one training (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from policy:kick: eval seed 1000 1.62 m/s, 7/10 accurate, fell 8/10, leg |da| 0.135 (policy:kick there: 1.60, 10/10, 0/10); the training return fell from ~530 to ~110 over the run, as in skills/kick_capped: every 1-1.5 M-frame fine-tune of the shipped kick tried so far falls more than it did. In training the sampled policy (std 0.27) fell in 62-81 % of its episodes at the start and 76 % at the end (21-29 % midway; train/scalars/episode/term_rate/fall.csv), its mean in 14 of 100 bezlab-eval attempts: what the fall penalty trains against is mostly the exploration noise's falls; not kept"
  claim: ""
  changes: [init_from, task.rewards.velocity_after_kick.angular]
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
    velocity_after_kick: {weight: -0.5, distance: 0.1, angular: true}
    height_after_kick: {weight: -5.0, target: 0.32, distance: 0.1}
    alive: {weight: 0.3}
    upright: {weight: 0.2}
    fall: {weight: -300.0}
    action_rate: {weight: -0.01}
  terminations:
    ball_in_goal: null
    too_far: null
