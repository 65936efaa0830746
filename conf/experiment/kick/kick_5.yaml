# @package _global_
# Kick experiment 5 (thesis appendix, "Kicking Motion Experiments"): no ground reward
# Note in the table: (none)

defaults:
  - kick_4
  - _self_

experiment:
  name: kick_5
  parent: kick_4
  init_from_parent: false
  change: "no ground reward"
  note: ""
  claim: ""
  changes: [task.rewards.ground.weight]
task:
  rewards:
    ground: {weight: 0.0}
