# @package _global_
# Kick experiment 22 (thesis appendix, "Kicking Motion Experiments"): 21 + new bound function for ball angle based on distance + checkpoint
# Note in the table: better

defaults:
  - kick_21
  - _self_

experiment:
  name: kick_22
  parent: kick_21
  change: "21 + new bound function for ball angle based on distance + checkpoint"
  note: "better"
  changes: [task.terminations.ball_out_of_bound.mode, task.terminations.ball_out_of_bound.checkpoint]
# allowed angle max(bound, atan(width / travel)); "checkpoint": not checked once the ball has
# travelled 0.5 m
task:
  terminations:
    ball_out_of_bound: {mode: distance, bound: 0.5, width: 0.1, checkpoint: 0.5}
