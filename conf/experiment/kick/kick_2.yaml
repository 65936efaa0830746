# @package _global_
# Kick experiment 2 (thesis appendix, "Kicking Motion Experiments"): Setting up
# Note in the table: (none)
# setting up 2: fall punishment 1 (death term)
defaults:
  - kick_1
  - _self_

experiment:
  name: kick_2
  parent: kick_1
  init_from_parent: false
  change: "Setting up"
  note: ""
  claim: ""
  changes: [task.rewards.death.weight]
task:
  rewards:
    death: {weight: -1.0, scale: 1.0}   # fall punishment 1
