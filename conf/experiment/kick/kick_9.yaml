# @package _global_
# Kick experiment 9 (thesis appendix, "Kicking Motion Experiments"): 6 but optimized
# Note in the table: (none)

defaults:
  - kick_6
  - _self_

experiment:
  name: kick_9
  parent: kick_6
  init_from_parent: false
  change: "6 but optimized"
  note: ""
  claim: ""
  changes: [algo.lr, frames]
# "optimized": read as PPO tuned for the kick, learning rate 1e-4 and twice the frames
algo:
  lr: 1.0e-4
frames: 6000000
