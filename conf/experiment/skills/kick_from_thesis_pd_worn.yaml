# @package _global_
# Skill recipe: policy:kick (skills/kick_from_thesis_pd_steady: 1.55-1.60 m/s, 96/100 accurate,
# 4 falls in 100 attempts) trained on over worn servos only (randomization=worn_servos: gain,
# stall torque, no-load speed and the gears' friction loss drawn apart), leaving the ground alone:
# under ground_and_servos (skills/kick_from_thesis_pd_robust) it grew rougher, slower and less
# accurate everywhere. Held out it fell 3/10 on physics=strict_servo, which lies inside these
# ranges: say so beside its numbers.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /randomization: worn_servos
  - _self_

experiment:
  name: skills/kick_from_thesis_pd_worn
  parent: skills/kick_from_thesis_pd_steady
  init_from_parent: true
  change: "from kick_from_thesis_pd_steady's result (policy:kick): randomization=worn_servos"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). Trained again 2026-12-23 (AMD EPYC Zen 3, 2 vCPU, 2.0 M frames, 9.8 min beside one training, one thread each, seed 0, init_from=policy:kick) and measured without its randomisation: seed 7 1.51 m/s, 3/10 accurate, fell 1/10; seed 1000 1.49, 6/10, fell 2/10. Held out (seed 7): strict_servo (inside its draws) 1.28 (85 %), 4/10, fell 1/10; low_friction 1.57, 2/10, fell 6/10; soft_contacts 1.16 (77 %), 2/10, fell 6/10. The tired servos held, the aim lost everywhere: not kept. Before: 2 M frames, 8.5 min beside one training (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from policy:kick (init_from=policy:kick, its critic included): eval seed 1000 1.43 m/s, 5/10 accurate, fell 2/10; seed 7 1.38, 2/10, fell 0/10; leg |da| 0.07, 3.7 % saturated. Held out (seed 7, in-distribution): strict_servo 1.11 m/s (80 %), 5/10, fell 2/10 (policy:kick: 1.37, 9/10, 3/10): one tired-servo fall fewer, bought with the kick's speed and aim in every physics; not kept"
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
