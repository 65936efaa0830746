# @package _global_
# Skill recipe: skills/walk_thesis_pd_clearance (the shipped thesis-physics walk paid for lifting
# its swing foot: 0.95-0.96 m/s straight, 0.52-0.64 toward random goals, no fall in 120 attempts,
# but 23.5 % of its leg actions at the bound, against issue 12's 14 % reference) trained on with
# the squared action penalised (action_l2 -0.1): joint targets kept off their bounds.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10, and no
# rougher than the reference (leg |da| 0.10, 14 % saturated).
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_clearance_calm
  parent: skills/walk_thesis_pd_clearance
  init_from_parent: true
  change: "from walk_thesis_pd_clearance's result: action_l2 -0.1, 1.5 M frames"
  note: ""
  claim: ""
  changes: [frames, init_from, task.rewards.action_l2.weight]
init_from: null  # the parent's result (init_from_parent)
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
