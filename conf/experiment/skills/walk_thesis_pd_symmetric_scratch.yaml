# @package _global_
# Skill recipe: skills/walk_thesis_pd_direct (the thesis-physics walk from scratch, the start of
# policy:walk_thesis_pd's chain) learnt with the mirror-symmetry loss from the first frame.
# Fine-tuning the finished walk with the loss (walk_thesis_pd_symmetric) made the policy
# mirror-equivariant but kept its lopsided posture (left hip roll and ankle roll, right hip yaw
# held at the bounds, 18.5 % saturated); in the default servos the loss from scratch gave an
# upright walk (walk_symmetric_scratch). The loss is the only change from walk_thesis_pd_direct.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10, leg
# |da| <= 0.10 and <= 14 % saturated.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /curriculum: walk_mixed_goal
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_scratch
  parent: skills/walk_thesis_pd_direct
  init_from_parent: false
  change: "walk_thesis_pd_direct with the mirror-symmetry loss (algo.symmetry_coef 1), from scratch"
  note: ""
  claim: ""
  changes: [algo.symmetry_coef]
algo:
  symmetry_coef: 1.0
frames: 4_500_000
task:
  rewards:
    velocity_forward: {max_speed: 1.5}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
