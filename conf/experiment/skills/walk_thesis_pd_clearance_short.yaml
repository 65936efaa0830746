# @package _global_
# Skill recipe: skills/walk_thesis_pd_clearance_narrow (shipped as policy:walk_thesis_pd: 0.98 m/s
# straight, 0.55-0.66 toward random goals) trained on with a shorter horizon (gamma 0.99 -> 0.98:
# 50 control steps, 0.83 s at 60 Hz, instead of 1.67 s). It cruises at 1.17-1.20 m/s but starts
# slowly (0.50 m/s over the first 0.5 s); the 2-m attempt is 1.9 s long, so the start is a quarter
# of it, and a shorter horizon weighs the next steps' speed more against the steps after.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_clearance_short
  parent: skills/walk_thesis_pd_clearance_narrow
  init_from_parent: true
  change: "from walk_thesis_pd_clearance_narrow's result: gamma 0.99 -> 0.98, 1.5 M frames"
  note: ""
  claim: ""
  changes: [algo.gamma]
init_from: null  # the parent's result (init_from_parent)
algo:
  init_from_std: 0.12
  gamma: 0.98
frames: 1_500_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -30.0}
    foot_clearance: {weight: 1.0, height: 0.03}
    action_l2: {weight: -0.1}
  terminations:
    goal_reached: {time_out: true}
