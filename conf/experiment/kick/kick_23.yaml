# @package _global_
# Kick experiment 23 (thesis appendix, "Kicking Motion Experiments"): 22 + bound = 0.3
# Note in the table: dof velocity does not work its too restricting

defaults:
  - kick_22
  - _self_

experiment:
  name: kick_23
  parent: kick_22
  init_from_parent: false
  change: "22 + bound = 0.3"
  note: "dof velocity does not work its too restricting"
  claim: "kick_velocity_m_s lower"   # the note, as a test: bezlab.compare
  changes: [task.terminations.ball_out_of_bound.bound]
task:
  terminations:
    ball_out_of_bound: {mode: distance, bound: 0.3}
