# @package _global_
# Kick experiment 17 (thesis appendix, "Kicking Motion Experiments"): 15 + scale feet 0.01 => 0.02
# Note in the table: more stable

defaults:
  - kick_15
  - _self_

experiment:
  name: kick_17
  parent: kick_15
  init_from_parent: false
  change: "15 + scale feet 0.01 => 0.02"
  note: "more stable"
  claim: ""
  changes: [task.rewards.ground.weight]
task:
  rewards:
    ground: {weight: 0.02}
