# @package _global_
# Skill recipe: skills/walk_symmetric_worn (policy:walk fine-tuned on worn servos) where the servos
# tire together (randomization=tired_worn_servos), without the servo error history: the control
# for walk_symmetric_worn_history_tired, which read the history and fell 4/10 on tired servos.
# Target (issue 12): strict_servo >= 80 % of the speeds, at most one extra fall in 10, the
# training-physics walk >= 0.6 / 0.4 m/s.
defaults:
  - override /randomization: tired_worn_servos
  - _self_

experiment:
  name: skills/walk_symmetric_tired_worn
  parent: skills/walk_symmetric_worn
  init_from_parent: false
  change: "from policy:walk as walk_symmetric_worn: randomization=tired_worn_servos, 3 M frames"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). 2026-12-22, AMD EPYC 2 vCPU, 3.0 M frames, 12.4 min alone on both cores with its evaluation, seed 0, from policy:walk. Seed 7: 0.661 / 0.399 m/s, fell 0 / 0 (random goals 0.001 under 0.4), walking on 0.733, fell 0/10; seed 1000: 0.639 / 0.396, fell 0 / 0; leg |da| 0.099-0.100, 3.7-3.8 % saturated. Held out (seed 7; strict_servo inside every range drawn): strict_servo 0.520 / 0.349 (79 % / 87 %), fell 1/10 and 2/10, walking on 3/10 (walk_symmetric_worn_history_tired, reading the history after 3 M frames of worn servos: 4 / 3); low_friction 0.585 / 0.281 (89 % / 70 %), fell 0 / 0, walking on 4/10; soft_contacts 0.698 / 0.322, fell 9/10 and 2/10, walking on 10/10. The fewest tired-servo falls of any walk here, without the history: drawing the strict_servo corner is what stops them, the history added nothing; it falls on soft ground 9/10 (policy:walk: 0/10) and its random-goal walk is under 0.4: not kept"
  claim: ""
  changes: [frames, init_from, randomization]
init_from: policy:walk  # walk_symmetric_steady's result
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
frames: 3_000_000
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
