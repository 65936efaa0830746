# @package _global_
# Kick experiment 30 (thesis appendix, "Kicking Motion Experiments"): 29 + bound = 0.008
# Note in the table: (none)

defaults:
  - kick_29
  - _self_

experiment:
  name: kick_30
  parent: kick_29
  init_from_parent: false
  change: "29 + bound = 0.008"
  note: ""
  claim: ""
  changes: [curriculum.schedules]
# variable bound: task.params.bound follows a schedule, tightening from 1.57 rad to 0.008
task:
  terminations:
    ball_out_of_bound: {mode: variable}
curriculum:
  schedules:
    - {param: task.params.bound, start: 1.57, end: 0.008, frames: [0, 1500000]}
