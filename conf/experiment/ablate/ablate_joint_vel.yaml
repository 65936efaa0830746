# @package _global_
# Observation ablation: the default walk without the `joint_vel` observation term.
defaults:
  - ablate_base
  - _self_

experiment:
  name: ablate_joint_vel
  parent: ablate_base
  init_from_parent: false
  change: "without joint_vel"
  note: ""
  claim: ""
  changes: [task.observations.joint_vel, task.observations.joint_vel.noise]
task:
  observations:
    joint_vel: null
