# @package _global_
# Skill recipe: the task-reward hop (skills/hop) in the thesis's physics (robot=thesis_pd: PD
# drives with 2.5 N m on every joint, no torque-speed line; sim=thesis: a 60 Hz policy), the
# source of the built-in clip `hop_thesis_pd` for the AMP jump in that profile.
defaults:
  - override /task: jump
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/hop_thesis_pd
  parent: skills/hop
  init_from_parent: false
  change: "the hop recipe in robot=thesis_pd sim=thesis"
  note: ""
  claim: ""
  changes: [frames, robot, sim]
frames: 2_000_000
task:
  rewards:
    airborne: {weight: 1.0}
    alive: {weight: 0.5}
    upright: {weight: 0.3}
    velocity_forward: {weight: 0.5, max_speed: 0.2}
    fall: {weight: -50.0, height: '${task.fall_height}'}
    action_rate: {weight: -0.01}
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
