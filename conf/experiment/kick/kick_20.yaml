# @package _global_
# Kick experiment 20 (thesis appendix, "Kicking Motion Experiments"): 13 + new bounding functions for ball angle = 0.3
# Note in the table: maybe not big enough

defaults:
  - kick_13
  - _self_

experiment:
  name: kick_20
  parent: kick_13
  init_from_parent: false
  change: "13 + new bounding functions for ball angle = 0.3"
  note: "maybe not big enough"
  claim: ""
  changes: [task.terminations.ball_out_of_bound.mode, task.terminations.ball_out_of_bound.bound]
task:
  terminations:
    ball_out_of_bound: {mode: fixed, bound: 0.3}
