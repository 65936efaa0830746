# @package _global_
# Kick experiment 12 (thesis appendix, "Kicking Motion Experiments"): 8 + revert ball scale
# Note in the table: walk forward too much maybe limit position movement. Reverting ball scale seems more balanced but slower kick

defaults:
  - kick_8
  - _self_

experiment:
  name: kick_12
  parent: kick_8
  change: "8 + revert ball scale"
  note: "walk forward too much maybe limit position movement. Reverting ball scale seems more balanced but slower kick"
  changes: [task.rewards.ball_velocity_forward.weight]
task:
  rewards:
    ball_velocity_forward: {weight: 1.0}
