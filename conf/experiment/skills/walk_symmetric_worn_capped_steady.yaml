# @package _global_
# Skill recipe: skills/walk_symmetric_worn_capped (policy:walk on worn servos, its speed paid up to
# 0.6 m/s: on tired servos, physics=strict_servo, it fell 4/10 straight where policy:walk falls
# 10/10, at 0.475 of its 0.651 m/s) trained on with falls costing more, -120 -> -200.
# Target (issue 12): strict_servo >= 80 % of the speeds, at most one extra fall in 10, the
# training-physics walk >= 0.6 / 0.4 m/s.
defaults:
  - override /randomization: worn_servos
  - _self_

experiment:
  name: skills/walk_symmetric_worn_capped_steady
  parent: skills/walk_symmetric_worn_capped
  init_from_parent: true
  change: "from walk_symmetric_worn_capped's result: fall -120 -> -200"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). 2026-12-22, AMD EPYC 2 vCPU, 3.0 M frames, 20.9 min beside one other training, seed 0, from skills/walk_symmetric_worn_capped's run. Seed 7: 0.620 / 0.390 m/s, fell 0 / 0 (under the 0.4 random-goal target); strict_servo 0.444 / 0.315 (72 % / 81 %), fell 2/10 and 3/10, walking on 2/10 (its parent: 4 / 2; policy:walk: 10 / 2); low_friction 0.601 / 0.325, fell 0 / 1; soft_contacts 0.648 / 0.363, fell 3 / 0, walking on 5/10. Seed 1000: 0.624 / 0.390, fell 0 / 0. Fewer straight falls on tired servos, more toward random goals and on soft ground, and the nominal walk slower: not kept"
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
    fall: {weight: -200.0}
    action_rate: {weight: -0.5}
  terminations:
    goal_reached: {time_out: true}
