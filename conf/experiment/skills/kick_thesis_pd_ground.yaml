# @package _global_
# Skill recipe: skills/kick_thesis_pd_smoother (shipped as policy:kick_thesis_pd: 2.15-2.21 m/s,
# 56/60 accurate, 3 falls in 60 in its training physics, but on a floor of half the friction it
# fell 8/10 and on soft contacts 5/10) trained on with the ground randomised (randomization=
# ground: friction 0.45-1.1 of nominal, contact time constants 0.8-3x).
# Target (issue 12, item 4): >= 80 % of the speed and at most one extra fall in 10 held out.
defaults:
  - override /task: kick
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/kick_thesis_pd_ground
  parent: skills/kick_thesis_pd_smoother
  init_from_parent: true
  change: "from kick_thesis_pd_smoother's result: randomization=ground (floor friction and contact softness), 1.5 M frames"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). Trained again 2026-12-23 (AMD EPYC Zen 3, 2 vCPU, 1.5 M frames, 23.5 min beside one training, one thread each, seed 0, init_from=policy:kick_thesis_pd) and measured without its randomisation: seed 7 2.29 m/s, 9/10 accurate, fell 3/10; seed 1000 2.01, 10/10, fell 0/10; leg |da| 0.060-0.065, 7.2-7.5 % saturated. Held out (seed 7, both inside its draws): low_friction 1.83 (80 %), 10/10, fell 3/10 (policy:kick_thesis_pd: 9/10); soft_contacts 2.06 (90 %), 7/10, fell 5/10 (policy:kick_thesis_pd: 6/10). Slippery ground held, soft ground not, and three falls in ten on the nominal floor (over the target's two): not kept. Before: 1.5 M frames, 33.5 min beside two or three trainings (AMD EPYC, one thread each), from kick_thesis_pd_smoother's run: eval seed 1000 1.85 m/s, 4/10 accurate, fell 1/10; seed 7 1.85, 3/10, fell 1/10, leg |da| 0.07; held out (seed 7): low_friction 1.24 m/s, 3/10, fell 3/10; soft_contacts 1.68, 0/10, fell 8/10 (in-distribution for this randomisation): the randomised ground cost the aim everywhere and did not stop the falls on soft ground; not kept"
  claim: ""
  changes: [algo.critic_warmup, frames, randomization]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 0
frames: 1_500_000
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
