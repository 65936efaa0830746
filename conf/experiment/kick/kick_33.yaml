# @package _global_
# Kick experiment 33 (thesis appendix, "Kicking Motion Experiments"): 25 + var bound
# Note in the table: (none)

defaults:
  - kick_25
  - _self_

experiment:
  name: kick_33
  parent: kick_25
  init_from_parent: false
  change: "25 + var bound"
  note: ""
  claim: ""
  changes: [task.terminations.ball_out_of_bound.mode, curriculum.schedules, curriculum.stages]
# variable bound: task.params.bound follows a schedule, tightening from 1.57 rad to 0.087, then relaxing to 0.3
task:
  terminations:
    ball_out_of_bound: {mode: variable}
curriculum:
  schedules:
    - {param: task.params.bound, start: 1.57, end: 0.087, frames: [0, 1500000], stage: tighten}
  stages:
    - {name: tighten, set: {}}
    - name: relax
      when: {frames: 2000000}
      set: {task.params.bound: 0.3}
