# @package _global_
# Kick experiment 3 (thesis appendix, "Kicking Motion Experiments"): Setting up
# Note in the table: (none)
# setting up 3: the ground reward on
defaults:
  - kick_2
  - _self_

experiment:
  name: kick_3
  parent: kick_2
  init_from_parent: false
  change: "Setting up"
  note: ""
  claim: ""
  changes: [task.rewards.ground.weight]
task:
  rewards:
    ground: {weight: 1.0}   # foot-corner contact sum
