# @package _global_
# Skill recipe: skills/kick_from_thesis_pd_steady's rewards (fall -1000, 5.5 s episodes) from the
# first frame, from policy:kick_thesis_pd, in one stage. The two-stage chain that made policy:kick
# (seed 0: 4 falls in 100 attempts) did not hold on training seed 1: its first stage (fall -600,
# 4 s episodes) drifted to a harder kick that falls (1.93 m/s, 4/10 accurate, fell 9/10) and the
# second then fell in every training episode. Here the kick never trains under the cheaper fall.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10, leg |da| <= 0.10, on every seed.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_from_thesis_pd_direct
  parent: skills/kick_from_thesis_pd_steady
  init_from_parent: false
  change: "kick_from_thesis_pd_steady in one stage, from policy:kick_thesis_pd, 3 M frames"
  note: "3 M frames, 14.6-16.5 min beside one or two trainings (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from policy:kick_thesis_pd, three training seeds: seed 0: eval seed 1000 1.07 m/s, 8/10 accurate, fell 1/10 (within 5 s 2/10); seed 7 0.92, 5/10, 2 (4). seed 1: seed 1000 1.62, 7/10, fell 2/10; seed 7 1.61, 6/10, 1 (1); seed 2 (40) 1.64, 20/40, 1/40 (1/40). seed 2: seed 1000 1.31, 10/10, fell 0/10; seed 7 1.47, 9/10, 0 (0). Every seed stands (4 falls in 80 attempts over the three) where the two-stage chain's seed 1 fell 10/10, but none kicks >= 1.5 m/s and accurately: one is slow, one inaccurate, one just under 1.5; not kept (the shipped kick is the chain's seed 0)"
  claim: ""
  changes: [init_from, frames]
init_from: policy:kick_thesis_pd
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 3_000_000
task:
  episode_length_s: 5.5
  critic_observations:
    lin_vel: {}
    foot_contacts: {}
  rewards:
    velocity_to_ball: {weight: 1.0, max_speed: 0.5, until_kicked: 0.05}
    ball_velocity_forward: {weight: 3.0, min_speed: 0.0, max_speed: 1.8}
    win: {weight: 0.2, bonus: 100.0, time_scaled: false}
    velocity_after_kick: {weight: -0.5, distance: 0.1}
    height_after_kick: {weight: -5.0, target: 0.32, distance: 0.1}
    alive: {weight: 0.3}
    upright: {weight: 0.2}
    fall: {weight: -1000.0}
    action_rate: {weight: -0.4}
  terminations:
    ball_in_goal: null
    too_far: null
