# @package _global_
# Kick experiment 19 (thesis appendix, "Kicking Motion Experiments"): 13 + fall punishment 1 => 2.5
# Note in the table: results in faster kicks

defaults:
  - kick_13
  - _self_

experiment:
  name: kick_19
  parent: kick_13
  init_from_parent: false
  change: "13 + fall punishment 1 => 2.5"
  note: "results in faster kicks"
  claim: "kick_velocity_m_s higher"   # the note, as a test: bezlab.compare
  changes: [task.rewards.death.scale]
task:
  rewards:
    death: {scale: 2.5}
