# @package _global_
# Walk experiment 4 (thesis appendix, "Walking Motion Experiments"): 10 velocity forward
# Note in the table: Most like a sprint
defaults:
  - walk_3
  - _self_

experiment:
  name: walk_4
  parent: walk_3
  change: "10 velocity forward"
  note: "Most like a sprint"
  changes: [task.rewards.velocity_forward.weight]
task:
  rewards:
    velocity_forward: {weight: 10.0}
