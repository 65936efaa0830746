# @package _global_
# Kick experiment 28 (thesis appendix, "Kicking Motion Experiments"): 24 + variable bound
# Note in the table: (none)

defaults:
  - kick_24
  - _self_

experiment:
  name: kick_28
  parent: kick_24
  init_from_parent: false
  change: "24 + variable bound"
  note: ""
  claim: ""
  changes: [task.terminations.ball_out_of_bound.mode, curriculum.schedules]
# variable bound: task.params.bound follows a schedule, tightening from 1.57 rad to 0.3
task:
  terminations:
    ball_out_of_bound: {mode: variable}
curriculum:
  schedules:
    - {param: task.params.bound, start: 1.57, end: 0.3, frames: [0, 1500000]}
