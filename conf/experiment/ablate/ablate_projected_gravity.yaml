# @package _global_
# Observation ablation: the default walk without the `projected_gravity` observation term.
defaults:
  - ablate_base
  - _self_

experiment:
  name: ablate_projected_gravity
  parent: ablate_base
  init_from_parent: false
  change: "without projected_gravity"
  note: ""
  claim: ""
  changes: [task.observations.projected_gravity, task.observations.projected_gravity.noise]
task:
  observations:
    projected_gravity: null
