# @package _global_
# Kick experiment 7 (thesis appendix, "Kicking Motion Experiments"): new feet and 0.01 * ball velocity
# Note in the table: (none)

defaults:
  - kick_6
  - _self_

experiment:
  name: kick_7
  parent: kick_6
  init_from_parent: false
  change: "new feet and 0.01 * ball velocity"
  note: ""
  claim: ""
  changes: [robot.feet, task.rewards.ball_velocity_forward.weight]
robot:
  feet: cleats   # new feet: the cleated sensor foot
task:
  rewards:
    ball_velocity_forward: {weight: 0.01}
