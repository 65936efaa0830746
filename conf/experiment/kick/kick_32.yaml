# @package _global_
# Kick experiment 32 (thesis appendix, "Kicking Motion Experiments"): 24 + var bound
# Note in the table: Best option

defaults:
  - kick_24
  - _self_

experiment:
  name: kick_32
  parent: kick_24
  init_from_parent: false
  change: "24 + var bound"
  note: "Best option"
  claim: "accuracy_of_10 highest"   # the note, as a test: bezlab.compare
  changes: [task.terminations.ball_out_of_bound.mode, curriculum.schedules, curriculum.stages]
# 32 differs from 28 by relaxing the bound after tightening it to 5 degrees (MISSION: "then
# relax them"); the schedule runs during the tighten stage only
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
