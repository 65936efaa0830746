# @package _global_
# Kick experiment 22 (thesis appendix, "Kicking Motion Experiments"): 21 + new bound function for ball angle based on distance + checkpoint
# Note in the table: better

defaults:
  - kick_21
  - _self_

experiment:
  name: kick_22
  parent: kick_21
  init_from_parent: true   # "+ checkpoint": starts from the parent's policy, trained first in the same sweep
  change: "21 + new bound function for ball angle based on distance + checkpoint"
  note: "better"
  claim: "accuracy_of_10 higher"   # the note, as a test: bezlab.compare
  changes: [task.terminations.ball_out_of_bound.mode]   # and the start: the parent's policy
# allowed angle max(bound, atan(width / travel)). "+ checkpoint" is read as the thesis's usual
# sense, training on from the parent's policy (init_from_parent); the bound's own `checkpoint`
# parameter (not checked once the ball has travelled that far) stays off.
task:
  terminations:
    ball_out_of_bound: {mode: distance, bound: 0.5, width: 0.1, checkpoint: null}
