# @package _global_
# Kick experiment 26 (thesis appendix, "Kicking Motion Experiments"): 24 + new dist height + 10* death scale
# Note in the table: too restricting

defaults:
  - kick_24
  - _self_

experiment:
  name: kick_26
  parent: kick_24
  init_from_parent: false
  change: "24 + new dist height + 10* death scale"
  note: "too restricting"
  claim: "kick_velocity_m_s lower"   # the note, as a test: bezlab.compare
  changes: [task.rewards.height.weight, task.rewards.death.scale]
task:
  rewards:
    height: {weight: -1.0}   # "dist height": |torso z - 0.325|
    death: {scale: 10.0}
