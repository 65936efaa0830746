# @package _global_
# Skill recipe: skills/walk_symmetric_worn_history (policy:walk reading its servos' recent errors,
# trained on worn servos) trained on where the servos tire together (randomization=
# tired_worn_servos): worn_servos drew gain, torque, speed and friction apart and so almost never
# the corner physics=strict_servo sits in, where it still fell 7/10.
# Target (issue 12): strict_servo >= 80 % of the speeds, at most one extra fall in 10, the
# training-physics walk >= 0.6 / 0.4 m/s.
defaults:
  - override /randomization: tired_worn_servos
  - _self_

experiment:
  name: skills/walk_symmetric_worn_history_tired
  parent: skills/walk_symmetric_worn_history
  init_from_parent: true
  change: "from walk_symmetric_worn_history's result: randomization=tired_worn_servos (the servos tire together)"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). 2026-12-22, AMD EPYC 2 vCPU, 3.0 M frames, 14.2 min on both cores with its evaluation (test runs beside it for about 3 min), seed 0, from skills/walk_symmetric_worn_history's run. Seed 7: 0.648 / 0.415 m/s, fell 0 / 0, walking on 0.696, fell 0/10; seed 1000: 0.624 / 0.410, fell 0 / 1; leg |da| 0.093-0.094, 0.9-1.0 % saturated. Held out (seed 7; strict_servo inside every range drawn): strict_servo 0.536 / 0.370 (83 % / 89 %), fell 4/10 and 3/10, walking on 5/10 (its parent: 7 / 4, walking on 8); low_friction 0.588 / 0.324 (91 % / 78 %), fell 0 / 2; soft_contacts 0.783 / 0.332, fell 8/10 and 3/10, walking on 10/10. The servos tiring together took three tired-servo falls in ten away and gave eight soft-ground falls, as drawing the servos did before (walk_symmetric_worn); not kept"
  claim: ""
  changes: [init_from, randomization]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
frames: 3_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.2
  observations:
    servo_error_history: {steps: 3, scale: 0.05}
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -120.0}
    action_rate: {weight: -0.5}
  terminations:
    goal_reached: {time_out: true}
