# @package _global_
# Kick experiment 24 (thesis appendix, "Kicking Motion Experiments"): 23 + win => 100 -(100 -time)
# Note in the table: better

defaults:
  - kick_23
  - _self_

experiment:
  name: kick_24
  parent: kick_23
  init_from_parent: false
  change: "23 + win => 100 -(100 -time)"
  note: "better"
  claim: "accuracy_of_10 higher"   # the note, as a test: bezlab.compare
  changes: [task.rewards.win.weight]
task:
  rewards:
    win: {weight: 1.0}   # bonus 100 scaled by the remaining episode time
