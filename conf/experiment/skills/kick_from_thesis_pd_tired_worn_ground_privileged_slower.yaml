# @package _global_
# Skill recipe: kick_from_thesis_pd_tired_worn_ground_privileged_slow (policy:kick_sturdy: training
# seed 0 met the nominal target and held the profiles; seeds 1 and 2 fell 2/10 and 5/10 on the
# nominal floor at leg |da| 0.14-0.16) with the learning rate started and capped at half of it
# (1.5e-4): if the smaller steps are what kept seed 0's kick, halving them again should keep the
# other seeds' too.
# Evaluated with the randomisation off. Every held-out profile lies inside the draws: say so
# beside their numbers.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /randomization: tired_worn_ground
  - _self_

experiment:
  name: skills/kick_from_thesis_pd_tired_worn_ground_privileged_slower
  parent: skills/kick_from_thesis_pd_tired_worn_ground_privileged_slow
  init_from_parent: false
  change: "kick_from_thesis_pd_tired_worn_ground_privileged_slow with the learning rate started and capped at 1.5e-4 (from 3e-4)"
  note: "2026-12-24, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 4.0 M frames, 23.6 and 20.9 min beside one training (one thread each, sim.nthread=1; /usr/bin/time), from policy:kick, its critic widened for the draws; evaluated without its randomisation; run on the two training seeds the parent did not reproduce on. Training seed 1: seed 7 1.45 m/s, 10/10 accurate, fell 0/10 (1000: 1.39, 10/10, fell 0/10); leg |da| 0.13; strict_servo 1.31 (90 %), 10/10, fell 0/10; low_friction 1.41 (98 %), 10/10, fell 1/10; soft_contacts 1.08 (75 %), 4/10, fell 2/10. Training seed 2: seed 7 1.46, 9/10, fell 0/10 (1000: 1.51, 10/10, fell 0/10); leg |da| 0.14; strict_servo 1.30 (89 %), 10/10, fell 0/10; low_friction 1.50 (102 %), 10/10, fell 0/10; soft_contacts 1.19 (81 %), 4/10, fell 1/10. (The parent from the same seeds: 1.58 and 1.44 m/s, fell 2/10 and 5/10.) The smaller steps keep both seeds on their feet on the nominal floor and on tired servos, at 1.39-1.51 m/s (under the 1.5 target on seed 7 both times), rougher than the 0.10 reference, and aiming 4/10 on soft ground; not kept"
  claim: ""
  changes: [algo.lr, algo.lr_max]
init_from: policy:kick  # kick_from_thesis_pd_steady's result
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
  lr: 1.5e-4
  lr_max: 1.5e-4  # half the parent's start and cap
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
