# @package _global_
# Skill recipe: the AMP jump in the thesis's physics (robot=thesis_pd sim=thesis). The reference
# is the built-in clip `hop_thesis_pd`, a motion Bez performs there: recorded from the task-reward
# hop (+experiment/skills=hop_thesis_pd) in that physics and kept because its servo targets, played back open loop, fly, land and stay up
# (bezlab.evaluation.record; the clip's meta says how it was made). The reward is AMP's style
# reward against it plus a small task term, stated: 0.25 x (airborne 1.0 + alive 1.0 per step,
# a fall -200), i.e. per step at most half the style reward's scale (style is in [0, 1]).
# Target (issue 13): >= 6 jumps in a row (flight phases, both feet off the floor), fell <= 1/10.
defaults:
  - override /task: jump
  - override /algo: amp
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/jump_thesis_pd
  parent: skills/hop_thesis_pd
  init_from_parent: false
  change: "AMP on the recorded thesis-physics hop clip, style 1.0 + task 0.25 (airborne 1, alive 1, fall -200)"
  note: "2 M frames, 25.2 min beside two trainings and the CI; shipped as policy:jump_thesis_pd: eval seed 1000 34.9 flights an attempt, fell 0/10, rise 10 mm, vz 0.65 m/s, pitch 2.4 deg; seed 7 35.1, fell 0/10, rise 12 mm; fresh judge 0.64 vs 0.05 untrained, joint-angle W1 to the clip 0.028 rad"
  claim: ""
  changes: [algo, task.rewards]
frames: 2_000_000
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  amp:
    clips: [hop_thesis_pd]
    task_weight: 0.25
    style_weight: 1.0
task:
  rewards:
    airborne: {weight: 1.0}
    alive: {weight: 1.0}
    fall: {weight: -200.0, height: '${task.fall_height}'}
