# @package _global_
# Kick experiment 29 (thesis appendix, "Kicking Motion Experiments"): 28 + bound = 0.01
# Note in the table: (none)

defaults:
  - kick_28
  - _self_

experiment:
  name: kick_29
  parent: kick_28
  init_from_parent: false
  change: "28 + bound = 0.01"
  note: ""
  claim: ""
  changes: [curriculum.schedules]
# variable bound: task.params.bound follows a schedule, tightening from 1.57 rad to 0.01
task:
  terminations:
    ball_out_of_bound: {mode: variable}
curriculum:
  schedules:
    - {param: task.params.bound, start: 1.57, end: 0.01, frames: [0, 1500000]}
