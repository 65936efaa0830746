# @package _global_
# Skill recipe: skills/walk_thesis_pd_clearance_calm (0.986-0.991 m/s straight, 0.53-0.64 toward
# random goals, no fall in 120 attempts, 23 % of its leg actions at the bound) trained on with
# the same rewards for 1.5 M frames more: does the speed keep rising?
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_clearance_calm_more
  parent: skills/walk_thesis_pd_clearance_calm
  init_from_parent: true
  change: "walk_thesis_pd_clearance_calm once more, from its own result, 1.5 M frames"
  note: "1.5 M frames, 8.7 min alone (AMD EPYC, 2 vCPU), in one sweep that trained its parents again (walk_thesis_pd_clearance, 2 M, 28.4 min beside the test suite: seed 1000 0.924 / 0.536, 25 % saturated, against 0.962 / 0.554 in its first run; walk_thesis_pd_clearance_calm, 1.5 M, 9.8 min: seed 1000 0.986 / 0.574, seed 7 0.976 / 0.530, seed 2 (40) 0.966 / 0.636, 21 % saturated): eval seed 1000 0.967 m/s straight, 0.576 toward random goals, fell 0/10 and 0/10; seed 7 0.987 / 0.542, fell 0 and 0; seed 2 (40) 0.968 / 0.650, fell 0/40 and 0/40; leg |da| 0.30, 21 % saturated. Held out (seed 7): low_friction 0.927 / 0.474, fell 0 and 0; soft_contacts 0.321 / 0.197, fell 10/10 and 7/10: the speed stopped rising (0.97-0.99 m/s straight, as its parent), toward random goals 2-6 % faster; still over the 14 % saturated reference and not held on soft ground; not shipped"
  claim: ""
  changes: []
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
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
