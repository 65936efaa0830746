# @package _global_
# Skill recipe: the walk in the default servos (MX-28/AX-12 torque-speed line): a straight goal,
# then half straight and half random goals (curriculum walk_mixed_goal, so the random stage keeps
# the straight walk), a forward-velocity cap of 0.7 m/s and a heavier fall penalty.
# Target (issue 12): >= 0.6 m/s straight (the real robot's best, LORM, is 0.488), >= 0.4 m/s
# toward random goals, fell <= 1/10.
defaults:
  - override /curriculum: walk_mixed_goal
  - _self_

experiment:
  name: skills/walk
  parent: null
  init_from_parent: false
  change: "default walk, velocity cap 0.5 -> 0.7 m/s, fall -10 -> -30, straight then mixed goals"
  note: "v1 (cap 0.8, fall -10, straight then random goals, 4 M frames): 0.50 / 0.29 m/s, fell 8/10 straight"
  claim: ""
  changes: []
frames: 4_000_000
task:
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -30.0}
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
