# @package _global_
# Kick experiment 12 (thesis appendix, "Kicking Motion Experiments"): 8 + revert ball scale
# Note in the table: walk forward too much maybe limit position movement. Reverting ball scale seems more balanced but slower kick

defaults:
  - kick_8
  - _self_

experiment:
  name: kick_12
  parent: kick_8
  init_from_parent: false
  change: "8 + revert ball scale"
  note: "walk forward too much maybe limit position movement. Reverting ball scale seems more balanced but slower kick"
  claim: "kick_velocity_m_s lower, pitch_deg lower"   # the note, as a test: bezlab.compare
  changes: [task.rewards.ball_velocity_forward.weight]
task:
  rewards:
    ball_velocity_forward: {weight: 1.0}
