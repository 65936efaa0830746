# @package _global_
# Skill recipe: kick_from_thesis_pd_tired_worn_ground (policy:kick on tired, worn servos and soft,
# slippery ground, 4 M frames: still 6/10 falls on tired servos and soft ground) with the episode's
# drawn physics in the critic's observation only (critic_observations.physics): the policy sees what
# it saw, and policy:kick's critic is widened for the draws (their inputs at zero weight), not started
# fresh as in kick_from_thesis_pd_tired_worn_ground_sensing, whose fresh critic let the kick fall in
# 87-95 % of its training episodes. Evaluated with the randomisation off.
# Every held-out profile lies inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /randomization: tired_worn_ground
  - _self_

experiment:
  name: skills/kick_from_thesis_pd_tired_worn_ground_privileged
  parent: skills/kick_from_thesis_pd_tired_worn_ground
  init_from_parent: false
  change: "kick_from_thesis_pd_tired_worn_ground with the drawn physics in its critic (widened from policy:kick's)"
  note: "2026-12-23, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 4.0 M frames, 23.2 min beside one training (one thread each, sim.nthread=1; 23.5 min with its evaluation, /usr/bin/time), seed 0, from policy:kick, its critic widened for the draws; evaluated without its randomisation. Seed 7: 1.79 m/s, 10/10 accurate, fell 2/10; seed 1000: 1.83, 10/10, fell 1/10; seed 2, 40 attempts: 1.78, 40/40, fell 4/40; leg |da| 0.117-0.119 (policy:kick 0.087), 7.0-8.0 % saturated. Held out (seed 7; every profile inside its draws): strict_servo 1.45 (81 %), 9/10, fell 4/10; low_friction 1.70, 10/10, fell 1/10; soft_contacts 1.71 (96 %), 10/10, fell 3/10. Seed 2, 40 attempts: strict_servo 1.48 (83 %), 37/40, fell 12/40 (37/40 within 5 s); low_friction 1.70, 40/40, fell 0/40; soft_contacts 1.73, 39/40, fell 8/40: soft and slippery ground held (at most one extra fall in 10), tired servos not (two extra). In training term_rate/fall 0.17-0.22 over its last fifth (kick_from_thesis_pd_tired_worn_ground, the same without the draws in its critic: 0.23-0.39). Training seed 1 (26.9 min beside one): seed 7 1.57, 6/10 accurate, fell 0/10 (1000: 1.54, 6/10, fell 1/10); strict_servo 1.42 (91 %), 6/10, fell 1/10; low_friction 1.55, 7/10, fell 1/10; soft_contacts 1.39 (89 %), 6/10, fell 2/10: steadier on tired servos, its aim lost. Training seed 2 (11.9 min alone on both cores): seed 7 1.67, 9/10, fell 2/10 (1000: 1.67, 10/10, fell 2/10); leg |da| 0.088-0.092; strict_servo 1.50 (90 %), 10/10, fell 5/10; low_friction 1.67, 9/10, fell 2/10; soft_contacts 1.64 (98 %), 5/10, fell 5/10; its training episodes fell 0.27-0.39 of the time to the end. Seed 0 rougher than the 0.10 reference and neither seed meets every target: not kept"
  claim: ""
  changes: [task.critic_observations.physics]
init_from: policy:kick  # kick_from_thesis_pd_steady's result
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
