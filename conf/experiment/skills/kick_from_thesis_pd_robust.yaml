# @package _global_
# Skill recipe: skills/kick_from_thesis_pd_steady (1.55-1.60 m/s, 96/100 accurate, 4 falls in 100
# attempts, all of them standing 5 s after the kick or falling within the 2 s) trained on under
# randomised ground and servos (randomization=ground_and_servos: floor friction x 0.45-1.1,
# contact time constants x 0.8-3, stall torque and no-load speed x 0.75-1.05): held out it kept
# its speed but fell 3/10 on tired servos and 9/10 on soft ground (seed 7). The held-out
# profiles are then inside the training distribution, and the table says so.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /randomization: ground_and_servos
  - _self_

experiment:
  name: skills/kick_from_thesis_pd_robust
  parent: skills/kick_from_thesis_pd_steady
  init_from_parent: true
  change: "from kick_from_thesis_pd_steady's result: randomization=ground_and_servos"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). 2 M frames, 12.1 min beside one or two trainings (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from kick_from_thesis_pd_steady's run (init_from=its checkpoint): eval seed 1000 1.62 m/s, 9/10 accurate, fell 0/10; seed 7 1.40, 8/10, fell 1/10, within 5 s 2/10; leg |da| 0.14. Held out (seed 7, in-distribution but for strict_servo's kp and friction loss): strict_servo 1.34 m/s, 7/10, fell 2/10; low_friction 1.38, 6/10, fell 5/10; soft_contacts 0.95, 0/10, fell 4/10, within 5 s 9/10 (_steady: 1.37 / 1.61 / 1.40, 9 / 9 / 3 accurate, fell 3 / 1 / 9): rougher, slower and less accurate everywhere, one tired-servo fall fewer; not kept"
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
