# @package _global_
# Skill recipe: policy:kick (skills/kick_from_thesis_pd_steady) trained on over soft ground only
# (randomization=soft_ground: contact time constants 1-3x, the friction left alone). On
# physics=soft_contacts it kicks at 90 % of its speed but 3/10 accurate and falls 8/10; the
# randomised friction beside the softness (skills/kick_thesis_pd_ground) lost the aim everywhere.
# physics=soft_contacts lies inside the range: say so beside its numbers.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /randomization: soft_ground
  - _self_

experiment:
  name: skills/kick_from_thesis_pd_soft
  parent: skills/kick_from_thesis_pd_steady
  init_from_parent: true
  change: "from kick_from_thesis_pd_steady's result (policy:kick): randomization=soft_ground"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). Measured again 2026-12-23 without the randomisation (seed 7): 1.53 m/s, 8/10 accurate, fell 0/10; seed 1000 1.55, 8/10, fell 0/10; leg |da| 0.150-0.151; soft_contacts (in-distribution) 1.21 (79 %), 10/10, fell 0/10; low_friction 1.49, 10/10, fell 0/10; strict_servo 1.24 (81 %), 10/10, fell 5/10: soft ground held, two aims in ten lost on the nominal floor, rougher than the 0.10 reference. Before: 2 M frames, 9.0 min beside one training (one thread each, sim.nthread=1; AMD EPYC Zen 3, 2 vCPU, 2026-12-23), from policy:kick (init_from=policy:kick, its critic included), seed 0: eval seed 7 1.23 m/s, 10/10 accurate, fell 1/10; seed 1000 1.34, 9/10, fell 0/10; leg |da| 0.13. Held out (seed 7): strict_servo 1.07 m/s, 7/10, fell 3/10; low_friction 1.31, 9/10, fell 1/10; soft_contacts (in-distribution) 0.65 m/s, 1/10, fell 9/10 (policy:kick there: 1.40, 3/10, fell 8/10): slower everywhere and no steadier on the soft ground it trained on; not kept"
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
