# @package _global_
# Base of the thesis's walk experiments: its formulation (task=walk_thesis: the observation
# table, VelocityForwardReward, fall termination) and the original code's win state, a goal
# reached within 0.01 m. Experiments 1-6 each state one change against the one they name.
defaults:
  - override /task: walk_thesis
  - _self_

experiment:
  name: walk_base
  parent: null
  init_from_parent: false
  change: "thesis walk formulation, win bound 0.01 m"
  note: ""
  claim: ""
  changes: []
task:
  rewards:
    goal_reached: {weight: 1.0, distance: 0.01}
  terminations:
    goal_reached: {distance: 0.01}
