# @package _global_
# Skill recipe: skills/walk_symmetric_worn_capped_steady (on worn servos, speed paid up to 0.6 m/s,
# fall -200: on tired servos, physics=strict_servo, it fell 2/10 straight and 3/10 toward random
# goals at 0.444 / 0.315 m/s) trained on with falls costing more again, -200 -> -300.
# Target (issue 12): strict_servo >= 80 % of the speeds, at most one extra fall in 10, the
# training-physics walk >= 0.6 / 0.4 m/s.
defaults:
  - override /randomization: worn_servos
  - _self_

experiment:
  name: skills/walk_symmetric_worn_capped_steadier
  parent: skills/walk_symmetric_worn_capped_steady
  init_from_parent: true
  change: "from walk_symmetric_worn_capped_steady's result: fall -200 -> -300"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). 2026-12-22, AMD EPYC 2 vCPU, 3.0 M frames, 21.8 min beside one other training, seed 0, from skills/walk_symmetric_worn_capped_steady's run. Seed 7: 0.606 / 0.405 m/s, fell 0 / 0; strict_servo 0.463 / 0.356 (76 % / 88 %), fell 4/10 and 3/10 (its parent: 2 / 3); low_friction 0.621 / 0.339, fell 2 / 0; soft_contacts 0.639 / 0.364, fell 0 / 1. Seed 1000: 0.608 / 0.411, fell 0 / 1. The tired-servo falls did not come down further (2-4 in 10 across these three stages): not kept"
  claim: ""
  changes: [task.rewards.fall.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
frames: 3_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.2
  rewards:
    velocity_forward: {max_speed: 0.6}
    fall: {weight: -300.0}
    action_rate: {weight: -0.5}
  terminations:
    goal_reached: {time_out: true}
