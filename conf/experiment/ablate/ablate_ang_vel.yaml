# @package _global_
# Observation ablation: the default walk without the `ang_vel` observation term.
defaults:
  - ablate_base
  - _self_

experiment:
  name: ablate_ang_vel
  parent: ablate_base
  init_from_parent: false
  change: "without ang_vel"
  note: ""
  claim: ""
  changes: [task.observations.ang_vel, task.observations.ang_vel.noise]
task:
  observations:
    ang_vel: null
