# @package _global_
# Observation ablation: the default walk without the `joint_pos` observation term.
defaults:
  - ablate_base
  - _self_

experiment:
  name: ablate_joint_pos
  parent: ablate_base
  init_from_parent: false
  change: "without joint_pos"
  note: ""
  claim: ""
  changes: [task.observations.joint_pos, task.observations.joint_pos.noise]
task:
  observations:
    joint_pos: null
