# @package _global_
# Kick experiment 31 (thesis appendix, "Kicking Motion Experiments"): 30 + bound = 0.009
# Note in the table: (none)

defaults:
  - kick_30
  - _self_

experiment:
  name: kick_31
  parent: kick_30
  init_from_parent: false
  change: "30 + bound = 0.009"
  note: ""
  claim: ""
  changes: [curriculum.schedules]
# variable bound: task.params.bound follows a schedule, tightening from 1.57 rad to 0.009
task:
  terminations:
    ball_out_of_bound: {mode: variable}
curriculum:
  schedules:
    - {param: task.params.bound, start: 1.57, end: 0.009, frames: [0, 1500000]}
