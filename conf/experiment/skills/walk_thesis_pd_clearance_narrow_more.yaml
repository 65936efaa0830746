# @package _global_
# Skill recipe: skills/walk_thesis_pd_clearance_narrow (shipped as policy:walk_thesis_pd: 0.98 m/s
# straight, 0.55-0.66 toward random goals) trained on with the same rewards and std for 1.5 M
# frames more: narrowing the std gained 1-2 % in 1.5 M frames; is the gain still rising?
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_clearance_narrow_more
  parent: skills/walk_thesis_pd_clearance_narrow
  init_from_parent: true
  change: "walk_thesis_pd_clearance_narrow once more, from its own result, 1.5 M frames"
  note: "1.5 M frames, 21.1 min beside two trainings (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_thesis_pd_clearance_narrow's run (init_from=its checkpoint): eval seed 1000 0.988 m/s straight, 0.562 toward random goals, fell 0/10 and 0/10; seed 7 0.972 / 0.560, fell 0 and 0; seed 2 (40) 0.991 / 0.677, fell 0/40 and 0/40; leg |da| 0.28-0.29, 20.1 % saturated (walk_thesis_pd_clearance_narrow: 0.981-0.983 / 0.551-0.657): within 1 % of where it started; not kept (skills/walk_thesis_pd_clearance_short, the same start with gamma 0.98, reached 1.0)"
  claim: ""
  changes: []
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  init_from_std: 0.12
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
