# @package _global_
# Observation ablation: the default walk without the `ang_vel` observation term.
defaults:
  - ablate_base
  - _self_

experiment:
  name: ablate_ang_vel
  parent: ablate_base
  change: "without ang_vel"
  note: ""
  changes: [task.observations.ang_vel, task.observations.ang_vel.noise]
task:
  observations:
    ang_vel: null
