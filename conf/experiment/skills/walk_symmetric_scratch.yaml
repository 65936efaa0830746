# @package _global_
# Skill recipe: skills/walk (the default walk from scratch) with the mirror-symmetry loss from
# the first update (algo.symmetry_coef, bezlab.objectives.symmetry): a gait both legs share from
# the start, instead of one made lopsided first and evened out later (skills/walk_symmetric).
# Target (issue 12): >= 0.6 m/s straight, >= 0.4 m/s toward random goals, fell <= 1/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /curriculum: walk_mixed_goal
  - _self_

experiment:
  name: skills/walk_symmetric_scratch
  parent: skills/walk
  init_from_parent: false
  change: "skills/walk with the symmetry loss 1.0"
  note: ""
  claim: ""
  changes: [algo.symmetry_coef]
algo:
  symmetry_coef: 1.0
frames: 4_000_000
task:
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -30.0}
