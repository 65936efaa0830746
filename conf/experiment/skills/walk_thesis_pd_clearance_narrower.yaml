# @package _global_
# Skill recipe: skills/walk_thesis_pd_clearance_narrow (policy:walk_thesis_pd since 2026-12-21:
# 0.98 m/s straight, 0.55-0.66 toward random goals; the std 0.24 -> 0.12 had gained 1-1.5 %
# straight) trained on with the std halved again, to 0.06 (algo.init_from_std): does a still
# narrower policy close the last 2 % to 1.0 m/s?
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_clearance_narrower
  parent: skills/walk_thesis_pd_clearance_narrow
  init_from_parent: true
  change: "from walk_thesis_pd_clearance_narrow's result: the policy's std reset to 0.06 (algo.init_from_std), 1.5 M frames"
  note: "1.5 M frames, 10.3 min alone (AMD EPYC, 2 vCPU), from walk_thesis_pd_clearance_narrow's run (policy:walk_thesis_pd; init_from=its checkpoint): eval seed 1000 0.972 m/s straight, 0.549 toward random goals, fell 0/10 and 0/10; seed 7 0.984 / 0.552, fell 0 and 0; seed 2 (40) 0.992 / 0.667, fell 0/40 and 0/40; leg |da| 0.29, 20.5 % saturated (walk_thesis_pd_clearance_narrow: 0.981-0.983 / 0.551-0.657): the same walk within a per cent, no nearer 1.0 m/s; not kept"
  claim: ""
  changes: [algo.init_from_std]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  init_from_std: 0.06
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
