# @package _global_
# Kick experiment 1 (thesis appendix, "Kicking Motion Experiments"): Setting up
# Note in the table: (none)
# setting up 1: the thesis's kick reward alone, fall termination: identical to kick_base, named as the table's first row
defaults:
  - kick_base
  - _self_

experiment:
  name: kick_1
  parent: kick_base
  init_from_parent: false
  change: "Setting up"
  note: ""
  claim: ""
  changes: []
task:
  rewards:
    velocity_to_ball: {weight: 1.0}
