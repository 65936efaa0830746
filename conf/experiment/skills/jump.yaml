# @package _global_
# Skill recipe: the AMP jump in the default servos. The reference is the built-in clip `hop`,
# a motion Bez really performs: recorded from the task-reward hop (+experiment/skills=hop) in this
# physics and kept because its servo targets, played back open loop, fly, land and stay up
# (bezlab.evaluation.record; the clip's meta says how it was made). The reward is AMP's style
# reward against it plus a small task term, stated: 0.25 x (airborne 1.0 + alive 0.5 + a fall
# -20), i.e. a quarter of the style reward's scale.
# Target (issue 13): >= 6 jumps in a row (flight phases, both feet off the floor), fell <= 1/10.
defaults:
  - override /task: jump
  - override /algo: amp
  - _self_

experiment:
  name: skills/jump
  parent: skills/hop
  init_from_parent: false
  change: "AMP on the recorded hop clip, style 1.0 + task 0.25 (airborne, alive, fall)"
  note: ""
  claim: ""
  changes: []
frames: 2_000_000
algo:
  amp:
    clips: [hop]
    task_weight: 0.25
    style_weight: 1.0
task:
  rewards:
    airborne: {weight: 1.0}
    alive: {weight: 0.5}
    fall: {weight: -20.0, height: '${task.fall_height}'}
