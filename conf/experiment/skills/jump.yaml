# @package _global_
# Skill recipe: the AMP jump in the default servos. The reference is the built-in clip `hop`,
# a motion Bez really performs: recorded from the task-reward hop (+experiment/skills=hop) in this
# physics and kept because its servo targets, played back open loop, fly, land and stay up
# (bezlab.evaluation.record; the clip's meta says how it was made). The reward is AMP's style
# reward against it plus a small task term, stated: 0.25 x (airborne 1.0 + alive 1.0 per step,
# a fall -200), i.e. per step at most half the style reward's scale (style is in [0, 1]).
# Target (issue 13): >= 6 jumps in a row (flight phases, both feet off the floor), fell <= 1/10.
defaults:
  - override /task: jump
  - override /algo: amp
  - _self_

experiment:
  name: skills/jump
  parent: skills/hop
  init_from_parent: false
  change: "AMP on the recorded hop clip, style 1.0 + task 0.25 (airborne 1, alive 1, fall -200)"
  note: "v2 (this file, 2 M frames, 13.2 min beside two trainings; shipped as policy:jump): eval seed 1000 32.8 flights an attempt, fell 0/10, rise 2 mm, vz 0.44 m/s, pitch 12.2 deg; seed 7 32.9, fell 0/10; fresh judge 0.52 vs 0.05 untrained, joint-angle W1 to the clip 0.064 rad. v1 (task alive 0.5, fall -20, 2 M frames, 11.3 min beside one training): 25.9 flights an attempt, rise 2 mm, fell 7/10 (eval seed 1000)"
  claim: ""
  changes: [algo, frames, task.rewards]
frames: 2_000_000
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  amp:
    clips: [hop]
    task_weight: 0.25
    style_weight: 1.0
task:
  rewards:
    airborne: {weight: 1.0}
    alive: {weight: 1.0}
    fall: {weight: -200.0, height: '${task.fall_height}'}
