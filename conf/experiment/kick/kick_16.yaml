# @package _global_
# Kick experiment 16 (thesis appendix, "Kicking Motion Experiments"): 13 + normalize feet scale to 0.01
# Note in the table: I don't think norm works

defaults:
  - kick_13
  - _self_

experiment:
  name: kick_16
  parent: kick_13
  init_from_parent: false
  change: "13 + normalize feet scale to 0.01"
  note: "I don't think norm works"
  claim: ""
  changes: [task.rewards.ground.weight]
# the ground reward normalised over the 8 corners: 0.01 / 8
task:
  rewards:
    ground: {weight: 0.00125}
