# @package _global_
# Kick experiment 4 (thesis appendix, "Kicking Motion Experiments"): Setting up
# Note in the table: (none)
# setting up 4: ball-velocity scale 10 (experiments 7 and 12 change and revert it)
defaults:
  - kick_3
  - _self_

experiment:
  name: kick_4
  parent: kick_3
  init_from_parent: false
  change: "Setting up"
  note: ""
  claim: ""
  changes: [task.rewards.ball_velocity_forward.weight]
task:
  rewards:
    ball_velocity_forward: {weight: 10.0}   # ball scale 10
