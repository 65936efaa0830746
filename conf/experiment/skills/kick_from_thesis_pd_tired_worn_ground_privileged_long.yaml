# @package _global_
# Skill recipe: kick_from_thesis_pd_tired_worn_ground_privileged's result (policy:kick, 4 M frames on
# tired, worn servos and soft, slippery ground with the draws in its critic: 1.79 m/s, 10/10, fell
# 2/10; strict_servo fell 4/10, soft_contacts 3/10) trained on 4 M frames more, unchanged: its
# training episodes were still falling less at the end (term_rate/fall 0.17-0.22).
# Evaluated with the randomisation off. Every held-out profile lies inside the draws: say so
# beside their numbers.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /randomization: tired_worn_ground
  - _self_

experiment:
  name: skills/kick_from_thesis_pd_tired_worn_ground_privileged_long
  parent: skills/kick_from_thesis_pd_tired_worn_ground_privileged
  init_from_parent: true
  change: "from kick_from_thesis_pd_tired_worn_ground_privileged's result, 4 M frames more in the same draws"
  note: "2026-12-23, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 4.0 M frames more (8 M from policy:kick), 27.2 min beside one training (one thread each, sim.nthread=1), seed 0, from kick_from_thesis_pd_tired_worn_ground_privileged's run (init_from=<its checkpoint.pt>); evaluated without its randomisation. Seed 7: 1.30 m/s, 4/10 accurate, fell 1/10; seed 1000: 1.24, 1/10, fell 0/10; leg |da| 0.098-0.099. Its training episodes fell more than where it started for its first half (term_rate/fall 0.48-0.71, from 0.17-0.22 at its parent's end; 0.24 at its end), and the kick lost its speed and aim: not kept"
  claim: ""
  changes: [init_from]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 4_000_000
task:
  episode_length_s: 5.5
  critic_observations:
    lin_vel: {}
    foot_contacts: {}
    physics: {}  # the episode's drawn factors; the critic widened for them, at zero weight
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
