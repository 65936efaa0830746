# @package _global_
# Observation ablation: the default walk without the `last_action` observation term.
defaults:
  - ablate_base
  - _self_

experiment:
  name: ablate_last_action
  parent: ablate_base
  init_from_parent: false
  change: "without last_action"
  note: ""
  claim: ""
  changes: [task.observations.last_action, task.observations.last_action.noise]
task:
  observations:
    last_action: null
