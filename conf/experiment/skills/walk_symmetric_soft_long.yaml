# @package _global_
# Skill recipe: skills/walk_symmetric_soft (policy:walk on soft ground only, 2 M frames: worse on
# the soft ground it trained on, 6/10 falls against policy:walk's 0/10) trained 5 M frames instead,
# to tell a fine-tune that had not got there yet from one that moves away.
# Target (issue 12): soft_contacts >= 80 % of the speeds, at most one extra fall in 10, the
# training-physics walk >= 0.6 / 0.4 m/s; physics=soft_contacts lies inside the range.
defaults:
  - override /randomization: soft_ground
  - _self_

experiment:
  name: skills/walk_symmetric_soft_long
  parent: skills/walk_symmetric_soft
  init_from_parent: false
  change: "from policy:walk as walk_symmetric_soft: 5 M frames instead of 2 M"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). Measured again 2026-12-23 without the randomisation (seed 7): 0.667 / 0.453 m/s, fell 0 / 1; seed 1000 0.666 / 0.457, fell 0 / 0; soft_contacts (in-distribution) 0.743 / 0.412, fell 0 / 1, walking on 10/10; low_friction 0.567 / 0.364, fell 0 / 0; strict_servo 0.567 / 0.379, fell 10 / 2: soft ground held over the 2 m attempt, at 14 % of the nominal straight speed. Before: 5 M frames, 19.2 min alone on both cores (19 min 22 s wall-clock with the evaluation; AMD EPYC Zen 3, 2 vCPU, 2026-12-23), from policy:walk (init_from=policy:walk, its critic included), seed 0: eval seed 7 0.747 / 0.408 m/s, fell 0/10 and 2/10; seed 1000 0.746 / 0.461, fell 0 and 0; walking on for the episode fell 8/10 (policy:walk 0/10); leg |da| 0.070, 0.2 % saturated. Held out (seed 7): strict_servo 0.621 / 0.381, fell 9/10 and 1/10; low_friction 0.676 / 0.368, fell 0 and 0; soft_contacts (in-distribution) 0.349 / 0.175 (47 % / 43 %), fell 6/10 and 8/10: worse on soft ground than after 2 M frames (walk_symmetric_soft: 0.483 / 0.223) and than policy:walk (0.617 / 0.408): the longer fine-tune moved further away; not kept"
  claim: ""
  changes: [frames, init_from]
init_from: policy:walk  # walk_symmetric_steady's result
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
frames: 5_000_000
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
