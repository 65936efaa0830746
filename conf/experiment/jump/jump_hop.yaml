# @package _global_
# A hop learned from a task reward instead of motion references (no AMP): pay every control step
# with both feet in the air, and staying up. It shows that Bez can leave the floor within its
# servos' limits; it is not the thesis's jump (it hops in place or backwards, see the README).
defaults:
  - override /task: jump
  - _self_

experiment:
  name: jump_hop
  parent: null
  init_from_parent: false
  change: "jump task with an airborne reward (1.0) and an alive reward (0.2), PPO without AMP"
  note: "2 M frames, 6.8 min: 1.6 flights an attempt, torso rise 0.059 m, 1.4 m backwards, fell 4/10"
  claim: ""
  changes: []
task:
  rewards:
    airborne: {weight: 1.0}
    alive: {weight: 0.2}
