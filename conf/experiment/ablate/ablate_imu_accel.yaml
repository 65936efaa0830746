# @package _global_
# Observation ablation: the default walk without the `imu_accel` observation term.
defaults:
  - ablate_base
  - _self_

experiment:
  name: ablate_imu_accel
  parent: ablate_base
  init_from_parent: false
  change: "without imu_accel"
  note: ""
  claim: ""
  changes: [task.observations.imu_accel, task.observations.imu_accel.noise]
task:
  observations:
    imu_accel: null
