# @package _global_
# Kick experiment 24 (thesis appendix, "Kicking Motion Experiments"): 23 + win => 100 -(100 -time)
# Note in the table: better

defaults:
  - kick_23
  - _self_

experiment:
  name: kick_24
  parent: kick_23
  change: "23 + win => 100 -(100 -time)"
  note: "better"
  changes: [task.rewards.win.weight]
task:
  rewards:
    win: {weight: 1.0}   # bonus 100 scaled by the remaining episode time
