# @package _global_
# Kick experiment 6 (thesis appendix, "Kicking Motion Experiments"): 0.01 * ground
# Note in the table: (none)

defaults:
  - kick_4
  - _self_

experiment:
  name: kick_6
  parent: kick_4
  init_from_parent: false
  change: "0.01 * ground"
  note: ""
  claim: ""
  changes: [task.rewards.ground.weight]
task:
  rewards:
    ground: {weight: 0.01}
