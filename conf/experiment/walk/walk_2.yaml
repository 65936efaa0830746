# @package _global_
# Walk experiment 2 (thesis appendix, "Walking Motion Experiments"): 0.5 velocity forward
# Note in the table: (none)
defaults:
  - walk_1
  - _self_

experiment:
  name: walk_2
  parent: walk_1
  init_from_parent: false
  change: "0.5 velocity forward"
  note: ""
  claim: ""
  changes: [task.rewards.velocity_forward.weight]
task:
  rewards:
    velocity_forward: {weight: 0.5}
