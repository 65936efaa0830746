# @package _global_
# Walk experiment 4 (thesis appendix, "Walking Motion Experiments"): 10 velocity forward
# Note in the table: Most like a sprint
defaults:
  - walk_3
  - _self_

experiment:
  name: walk_4
  parent: walk_3
  init_from_parent: false
  change: "10 velocity forward"
  note: "Most like a sprint"
  claim: "velocity_straight_m_s highest"   # the note, as a test: bezlab.compare
  changes: [task.rewards.velocity_forward.weight]
task:
  rewards:
    velocity_forward: {weight: 10.0}
