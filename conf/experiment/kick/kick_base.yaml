# @package _global_
# Base of the thesis's kick experiments: task=kick (the thesis's reward: VelocityForwardReward
# toward the ball + BallVelocityForwardReward toward the goal, weight 1 each; fall termination).
defaults:
  - override /task: kick
  - _self_

experiment:
  name: kick_base
  parent: null
  init_from_parent: false
  change: "the thesis's kick formulation"
  note: ""
  claim: ""
  changes: []
