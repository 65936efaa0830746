# @package _global_
# Observation ablation: the default walk without the `goal_dir` observation term.
defaults:
  - ablate_base
  - _self_

experiment:
  name: ablate_goal_dir
  parent: ablate_base
  init_from_parent: false
  change: "without goal_dir"
  note: ""
  claim: ""
  changes: [task.observations.goal_dir, task.observations.goal_dir.noise]
task:
  observations:
    goal_dir: null
