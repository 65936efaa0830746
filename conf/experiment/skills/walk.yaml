# @package _global_
# Skill recipe: the walk in the default servos (MX-28/AX-12 torque-speed line), straight goal
# then the thesis's random goals (curriculum walk_random_goal). Target (issue 12): >= 0.6 m/s
# straight (the real robot's best, LORM, is 0.488), >= 0.4 m/s toward random goals, fell <= 1/10.
defaults:
  - override /curriculum: walk_random_goal
  - _self_

experiment:
  name: skills/walk
  parent: null
  change: "default walk, forward-velocity cap 0.5 -> 0.8 m/s, straight then random goals"
  note: ""
  changes: []
frames: 4_000_000
task:
  rewards:
    velocity_forward: {max_speed: 0.8}
