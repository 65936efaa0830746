# @package _global_
# Skill recipe: policy:walk (walk_symmetric_steady) fine-tuned on worn servos (randomization=
# worn_servos: gain, stall torque and no-load speed drawn apart, and the gears' dry friction
# 1-2.2x). walk_symmetric_servos drew the first three and still fell 8/10 on physics=strict_servo;
# the doubled friction loss, which it never drew, beside the weaker drive fells policy:walk 4/10.
# Target (issue 12): strict_servo >= 80 % of the speeds, at most one extra fall in 10, the
# training-physics walk >= 0.6 / 0.4 m/s.
defaults:
  - override /randomization: worn_servos
  - _self_

experiment:
  name: skills/walk_symmetric_worn
  parent: skills/walk_symmetric_steady
  init_from_parent: true
  change: "from walk_symmetric_steady's result: randomization=worn_servos (servos plus friction loss 1-2.2x), 2 M frames"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). 2 M frames, 12.2 min beside one training (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from policy:walk (walk_symmetric_steady's result, its critic included; init_from=policy:walk): eval seed 1000 0.671 m/s straight, 0.423 toward random goals, fell 0/10 and 0/10; seed 7 0.659 / 0.419, fell 0 and 0; head pitch 6.4-6.7 degrees, leg |da| 0.086, 0.4-0.5 % saturated. Held out (seed 7; strict_servo inside every range drawn): strict_servo 0.535 / 0.316 (81 % / 76 %), fell 8/10 and 1/10 (policy:walk: 10 and 2); low_friction 0.575 / 0.360, fell 0 and 0; soft_contacts 0.770 / 0.411, fell 6/10 and 0/10 (policy:walk: 0 and 2). Drawing the friction loss too took two tired-servo falls in ten away and gave six soft-ground falls: 15 % slower than policy:walk straight, the straight walk still falls on tired servos; not kept"
  claim: ""
  changes: [randomization]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.2
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -120.0}
    action_rate: {weight: -0.5}
  terminations:
    goal_reached: {time_out: true}
