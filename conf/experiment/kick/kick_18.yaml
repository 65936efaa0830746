# @package _global_
# Kick experiment 18 (thesis appendix, "Kicking Motion Experiments"): 15 + old feet
# Note in the table: cleats does not work

defaults:
  - kick_15
  - _self_

experiment:
  name: kick_18
  parent: kick_15
  init_from_parent: false
  change: "15 + old feet"
  note: "cleats does not work"
  claim: "kick_velocity_m_s lower"   # the note, as a test: bezlab.compare
  changes: [robot.feet]
robot:
  feet: flat
