# @package _global_
# Observation ablation: the default walk without the `projected_gravity` observation term.
defaults:
  - ablate_base
  - _self_

experiment:
  name: ablate_projected_gravity
  parent: ablate_base
  change: "without projected_gravity"
  note: ""
  changes: [task.observations.projected_gravity, task.observations.projected_gravity.noise]
task:
  observations:
    projected_gravity: null
