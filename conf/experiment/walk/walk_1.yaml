# @package _global_
# Walk experiment 1 (thesis appendix, "Walking Motion Experiments"): 0.1 velocity forward
# Note in the table: (none)
defaults:
  - walk_base
  - _self_

experiment:
  name: walk_1
  parent: walk_base
  init_from_parent: false
  change: "0.1 velocity forward"
  note: ""
  claim: ""
  changes: [task.rewards.velocity_forward.weight]
task:
  rewards:
    velocity_forward: {weight: 0.1}
