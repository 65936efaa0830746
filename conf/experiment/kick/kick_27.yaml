# @package _global_
# Kick experiment 27 (thesis appendix, "Kicking Motion Experiments"): 25 + bound = 1.57
# Note in the table: better but less accurate

defaults:
  - kick_25
  - _self_

experiment:
  name: kick_27
  parent: kick_25
  init_from_parent: false
  change: "25 + bound = 1.57"
  note: "better but less accurate"
  claim: "kick_velocity_m_s higher, accuracy_of_10 lower"   # the note, as a test: bezlab.compare
  changes: [task.terminations.ball_out_of_bound.bound]
task:
  terminations:
    ball_out_of_bound: {mode: distance, bound: 1.57}
