# @package _global_
# Kick experiment 13 (thesis appendix, "Kicking Motion Experiments"): 12 + linear velocity after 0.1m stop moving
# Note in the table: Does not work. stops movement but worsens stabilization

defaults:
  - kick_12
  - _self_

experiment:
  name: kick_13
  parent: kick_12
  init_from_parent: false
  change: "12 + linear velocity after 0.1m stop moving"
  note: "Does not work. stops movement but worsens stabilization"
  claim: "pitch_deg higher"   # the note, as a test: bezlab.compare
  changes: [task.rewards.velocity_after_kick.weight]
task:
  rewards:
    velocity_after_kick: {weight: -1.0, distance: 0.1}
