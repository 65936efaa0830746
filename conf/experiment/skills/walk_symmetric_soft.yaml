# @package _global_
# Skill recipe: policy:walk (walk_symmetric_steady) fine-tuned on soft ground only
# (randomization=soft_ground: contact time constants 1-3x). On physics=soft_contacts it keeps 79 %
# of its straight speed on seed 7 (0.617 of 0.779 m/s) and falls 2/10 toward random goals (0 on the
# nominal floor): one point and one fall over issue 12's held-out target.
# Target (issue 12): soft_contacts >= 80 % of the speeds, at most one extra fall in 10, the
# training-physics walk >= 0.6 / 0.4 m/s; physics=soft_contacts lies inside the range.
defaults:
  - override /randomization: soft_ground
  - _self_

experiment:
  name: skills/walk_symmetric_soft
  parent: skills/walk_symmetric_steady
  init_from_parent: true
  change: "from walk_symmetric_steady's result (policy:walk): randomization=soft_ground, 2 M frames"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). Measured again 2026-12-23 without the randomisation (seed 7): 0.643 / 0.441 m/s, fell 0 / 2; seed 1000 0.640 / 0.479, fell 0 / 1; soft_contacts (in-distribution) 0.754 / 0.407, fell 0 / 1, walking on 0/10; low_friction 0.562 / 0.377, fell 0 / 3; strict_servo 0.598 / 0.412, fell 9 / 2: soft ground held, at 17 % of the nominal straight speed. Before: 2 M frames, 12.9 min beside one training (one thread each, sim.nthread=1; AMD EPYC Zen 3, 2 vCPU, 2026-12-23), from policy:walk (init_from=policy:walk, its critic included), seed 0: eval seed 7 0.738 / 0.425 m/s, fell 0/10 and 0/10; seed 1000 0.726 / 0.437, fell 0 and 1; leg |da| 0.071, 1.2 % saturated. Held out (seed 7): strict_servo 0.689 / 0.409 (93 % / 96 %), fell 7/10 and 2/10 (policy:walk 10 and 2); low_friction 0.705 / 0.356, fell 0 and 3; soft_contacts (in-distribution) 0.483 / 0.223 (65 % / 52 %), fell 6/10 and 5/10 (policy:walk there: 0.617 / 0.408, fell 0 and 2): worse on the soft ground it trained on; not kept"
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
