# @package _global_
# Kick experiment 10 (thesis appendix, "Kicking Motion Experiments"): 8 + new feet
# Note in the table: (none)

defaults:
  - kick_8
  - _self_

experiment:
  name: kick_10
  parent: kick_8
  init_from_parent: false
  change: "8 + new feet"
  note: ""
  claim: ""
  changes: [robot.feet]
robot:
  feet: cleats
