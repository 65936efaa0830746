# @package _global_
# Kick experiment 14 (thesis appendix, "Kicking Motion Experiments"): 12 + new velocity calculations
# Note in the table: Same but a little worse

defaults:
  - kick_12
  - _self_

experiment:
  name: kick_14
  parent: kick_12
  init_from_parent: false
  change: "12 + new velocity calculations"
  note: "Same but a little worse"
  claim: ""
  changes: [task.rewards.velocity_to_ball.max_speed]
# "new velocity calculations": read as the robot's velocity reward capped at 0.5 m/s
task:
  rewards:
    velocity_to_ball: {max_speed: 0.5}
