# @package _global_
# Kick experiment 21 (thesis appendix, "Kicking Motion Experiments"): 13 + new bound function for ball angle using vectors
# Note in the table: much better

defaults:
  - kick_13
  - _self_

experiment:
  name: kick_21
  parent: kick_13
  init_from_parent: false
  change: "13 + new bound function for ball angle using vectors"
  note: "much better"
  claim: "accuracy_of_10 higher"   # the note, as a test: bezlab.compare
  changes: [task.terminations.ball_out_of_bound.bound]
# the ball's displacement within 0.5 rad of the goal vector
task:
  terminations:
    ball_out_of_bound: {mode: vector, bound: 0.5}
