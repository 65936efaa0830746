# @package _global_
# Skill recipe: skills/walk_thesis_pd_clearance_narrow (shipped as policy:walk_thesis_pd: 0.98 m/s
# straight, 0.55-0.66 toward random goals, 1 fall in 120 attempts) trained on with the fall penalty
# a third of what it was (-30 -> -10). The walk has falls to spare (issue 12 allows 2/10) and is
# 2 % short of 1.0 m/s straight, most of it in its start (0.50 m/s over the first 0.5 s, 1.17-1.20
# m/s cruising): does a cheaper fall buy a bolder start?
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_clearance_bold
  parent: skills/walk_thesis_pd_clearance_narrow
  init_from_parent: true
  change: "from walk_thesis_pd_clearance_narrow's result: fall -30 -> -10, 1.5 M frames"
  note: "1.5 M frames, 17.6 min beside one or two trainings (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_thesis_pd_clearance_narrow's run (init_from=its checkpoint): eval seed 1000 0.973 m/s straight, 0.572 toward random goals, fell 0/10 and 0/10; seed 7 0.982 / 0.563, fell 0 and 0; leg |da| 0.30, 20.4 % saturated (walk_thesis_pd_clearance_narrow: 0.982-0.983 / 0.551-0.563): the cheaper fall bought no bolder start; not kept"
  claim: ""
  changes: [task.rewards.fall.weight]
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
    fall: {weight: -10.0}
    foot_clearance: {weight: 1.0, height: 0.03}
    action_l2: {weight: -0.1}
  terminations:
    goal_reached: {time_out: true}
