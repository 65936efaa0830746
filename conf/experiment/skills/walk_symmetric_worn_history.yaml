# @package _global_
# Skill recipe: skills/walk_symmetric_worn (policy:walk fine-tuned on worn servos) with the
# servos' recent position errors in the observation (servo_error_history: target - joint
# position over the last 3 control steps). Without them the policy cannot tell tired servos from
# fresh ones and walks cautiously on all of them (walk_symmetric_worn: 15 % slower nominally) or
# falls on the tired ones (policy:walk: strict_servo fell 10/10). policy:walk's networks are
# widened for the new inputs at zero weight, so the run starts from its walk exactly.
# Target (issue 12): strict_servo >= 80 % of the speeds, at most one extra fall in 10, the
# training-physics walk >= 0.6 / 0.4 m/s.
defaults:
  - override /randomization: worn_servos
  - _self_

experiment:
  name: skills/walk_symmetric_worn_history
  parent: skills/walk_symmetric_worn
  init_from_parent: false
  change: "from policy:walk as walk_symmetric_worn, the servo error history observed, 3 M frames"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). 2026-12-22, AMD EPYC 2 vCPU, 3.0 M frames, 12.9 min on both cores with its evaluation (another run's evaluations beside it for about 2 min), seed 0, from policy:walk widened for the new term. Seed 7: 0.630 / 0.406 m/s, fell 0 / 0, walking on 0.694 m/s, fell 0/10; seed 1000: 0.643 / 0.420, fell 0 / 0; leg |da| 0.083, 0.0 % saturated. Held out (seed 7; strict_servo inside every range drawn): strict_servo 0.514 / 0.374 (82 % / 92 %), fell 7/10 and 4/10, walking on 8/10; low_friction 0.528 / 0.293 (84 % / 72 %), fell 0 / 2; soft_contacts 0.653 / 0.347 (104 % / 85 %), fell 0 / 1. Reading the servos' errors did not stop the tired-servo falls (walk_symmetric_worn, without them: 8 / 1); trained on where the servos tire together in walk_symmetric_worn_history_tired; not kept"
  claim: ""
  changes: [frames, init_from, task.observations.servo_error_history]
init_from: policy:walk  # walk_symmetric_steady's result, widened for the new observation term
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
