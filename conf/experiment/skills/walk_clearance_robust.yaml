# @package _global_
# Skill recipe: skills/walk_clearance (the shipped walk paid for lifting its swing foot: held out
# on soft ground it fell 2/10 straight instead of 10/10, but 9/10 on tired servos,
# physics=strict_servo) trained on with the ground and the servos randomised
# (randomization=ground_and_servos: friction 0.45-1.1, contact time constants 0.8-3x, stall
# torque and no-load speed 0.75-1.05; the held-out profiles lie inside).
# Target (issue 12, item 4): >= 80 % of every speed and at most one extra fall in 10 held out,
# the training-physics targets kept (>= 0.6 m/s straight, >= 0.4 toward random goals, fell <= 1/10).
defaults:
  - override /randomization: ground_and_servos
  - _self_

experiment:
  name: skills/walk_clearance_robust
  parent: skills/walk_clearance
  init_from_parent: true
  change: "from walk_clearance's result: randomization=ground_and_servos, 2 M frames"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). 2 M frames, 11.7 min beside two trainings (AMD EPYC, one thread each), from walk_clearance's run: eval seed 1000 0.538 m/s straight, 0.328 toward random goals, fell 0/10 and 1/10; seed 7 0.540 / 0.235, fell 0 and 2. Held out (seed 7, in-distribution): strict_servo 0.472 / 0.203, fell 3/10 and 3/10; soft_contacts 0.557 / 0.149, fell 8/10 and 5/10; low_friction 0.538 / 0.223, fell 0 and 1 (walk_clearance: 9/10 on tired servos, 2/10 on soft ground): the randomised servos halve the tired-servo falls as before, and the randomised ground brings the soft-ground falls back; slower everywhere; not kept"
  claim: ""
  changes: [init_from, randomization]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 0
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.3
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -60.0}
    foot_clearance: {weight: 0.5, height: 0.03}
  terminations:
    goal_reached: {time_out: true}
