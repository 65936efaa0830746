# @package _global_
# Kick experiment 11 (thesis appendix, "Kicking Motion Experiments"): 9 + new feet
# Note in the table: (none)

defaults:
  - kick_9
  - _self_

experiment:
  name: kick_11
  parent: kick_9
  init_from_parent: false
  change: "9 + new feet"
  note: ""
  claim: ""
  changes: [robot.feet]
robot:
  feet: cleats
