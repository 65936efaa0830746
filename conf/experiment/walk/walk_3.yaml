# @package _global_
# Walk experiment 3 (thesis appendix, "Walking Motion Experiments"): 1 velocity forward and change win state bounds 0.01 => 0.1
# Note in the table: best balance
defaults:
  - walk_2
  - _self_

experiment:
  name: walk_3
  parent: walk_2
  init_from_parent: false
  change: "1 velocity forward and change win state bounds 0.01 => 0.1"
  note: "best balance"
  claim: "pitch_deg lowest"   # the note, as a test: bezlab.compare
  changes: [task.rewards.velocity_forward.weight, task.rewards.goal_reached.distance, task.terminations.goal_reached.distance]
task:
  rewards:
    velocity_forward: {weight: 1.0}
    goal_reached: {distance: 0.1}   # the win state's bound 0.01 -> 0.1 m, reward and termination
  terminations:
    goal_reached: {distance: 0.1}
