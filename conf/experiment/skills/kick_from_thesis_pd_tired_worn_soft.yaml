# @package _global_
# Skill recipe: policy:kick (skills/kick_from_thesis_pd_steady) trained on tired, worn servos and
# soft ground at once (randomization=tired_worn_soft): physics=strict_servo and soft_contacts each
# inside its draws. Its soft-ground twin, kick_from_thesis_pd_soft, measured with the randomisation
# off, held soft ground (10/10, no fall) and fell 5/10 on tired servos.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /randomization: tired_worn_soft
  - _self_

experiment:
  name: skills/kick_from_thesis_pd_tired_worn_soft
  parent: skills/kick_from_thesis_pd_steady
  init_from_parent: true
  change: "from kick_from_thesis_pd_steady's result (policy:kick): randomization=tired_worn_soft (tired, worn servos and soft ground)"
  note: "2026-12-23, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 2.0 M frames, 16.9 min beside one training (one thread each), seed 0, from policy:kick (init_from=policy:kick). Evaluated without its randomisation (bezlab-eval's default). Seed 7: 1.47 m/s, 8/10 accurate, fell 2/10; seed 1000: 1.44, 9/10, fell 1/10; leg |da| 0.167-0.174, 2.4-3.0 % saturated. Held out (seed 7; strict_servo and soft_contacts inside its draws): strict_servo 1.13 (77 %), 8/10, fell 5/10; low_friction 1.47, 7/10, fell 0/10; soft_contacts 1.21 (83 %), 5/10, fell 4/10. Worse than the soft ground alone (kick_from_thesis_pd_soft: 1.53, 8/10, fell 0; soft 10/10 and no fall) on every profile, rougher than the 0.10 reference: not kept"
  claim: ""
  changes: [randomization]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 2_000_000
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
