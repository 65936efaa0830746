# @package _global_
# Skill recipe: skills/walk_symmetric_tired_worn (policy:walk fine-tuned on tired, worn servos) on
# soft ground as well (randomization=tired_worn_soft): the held-out strict_servo and soft_contacts
# profiles both inside its draws. Evaluated with the randomisation off (bezlab-eval's default).
# Target (issue 12): strict_servo, low_friction and soft_contacts >= 80 % of the speeds, at most
# one extra fall in 10, the training-physics walk >= 0.6 / 0.4 m/s.
defaults:
  - override /randomization: tired_worn_soft
  - _self_

experiment:
  name: skills/walk_symmetric_tired_worn_soft
  parent: skills/walk_symmetric_tired_worn
  init_from_parent: false
  change: "walk_symmetric_tired_worn on soft ground too: randomization=tired_worn_soft, 4 M frames"
  note: "2026-12-23, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 4.0 M frames, 46.3 min beside one or two trainings and test runs (3.1 k frames/s alone at its start), seed 0, from policy:walk; evaluated without its randomisation (bezlab-eval's default). Seed 7: 0.630 / 0.375 m/s, fell 0 / 1; seed 1000: 0.631 / 0.445, fell 0 / 0; walking on 0.678, fell 0/10; leg |da| 0.096, 1.8 % saturated. Held out (seed 7; strict_servo and soft_contacts inside its draws): strict_servo 0.508 / 0.352 (81 % / 94 %), fell 0 / 1 (met: the first walk here with no straight fall on tired servos; policy:walk 10/10); soft_contacts 0.838 / 0.377 (133 % / 100 %), fell 0 / 1, walking on 7/10 (met); low_friction 0.569 / 0.305 (90 % / 81 %), fell 0 / 3 (two extra random-goal falls: not met; it never drew the friction). It pays 19 % of policy:walk's straight speed (0.630 against 0.779) and is under 0.4 toward random goals on seed 7: not shipped; walk_symmetric_tired_worn_ground draws the friction too"
  claim: ""
  changes: [frames, randomization]
init_from: policy:walk  # walk_symmetric_steady's result
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
frames: 4_000_000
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
