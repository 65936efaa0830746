# @package _global_
# Skill recipe: skills/walk_thesis_pd_clearance_calm (0.986-0.991 m/s straight, 0.53-0.64 toward
# random goals, no fall in 120 attempts, but still 23 % of its leg actions at the bound under
# action_l2 -0.1) trained on with the squared action penalised three times as much.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10, and no
# rougher than the reference (leg |da| 0.10, 14 % saturated).
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_clearance_calmer
  parent: skills/walk_thesis_pd_clearance_calm
  init_from_parent: true
  change: "from walk_thesis_pd_clearance_calm's result: action_l2 -0.1 -> -0.3, 1.5 M frames"
  note: "1.5 M frames, 12.4 min alone on one thread (AMD EPYC), from walk_thesis_pd_clearance_calm's run: eval seed 1000 0.982 m/s straight, 0.462 toward random goals, fell 0/10 and 1/10; seed 7 0.972 / 0.496, fell 0 and 0; leg |da| 0.32, 18-18.5 % saturated (walk_thesis_pd_clearance_calm: 0.989-0.991 / 0.533-0.553, 23 %): a third fewer saturated actions for 1 % of the straight speed and 7-16 % toward random goals; still over the 14 % reference; not shipped"
  claim: ""
  changes: [task.rewards.action_l2.weight]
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
    action_l2: {weight: -0.3}
  terminations:
    goal_reached: {time_out: true}
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
