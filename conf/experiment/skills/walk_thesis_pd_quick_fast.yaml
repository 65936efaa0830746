# @package _global_
# Skill recipe: skills/walk_thesis_pd_symmetric_fast in 1.5 M frames instead of 2 M, the first of
# three shortened stages after walk_thesis_pd_symmetric_scratch: policy:walk_thesis_pd's chain
# (9.5 M frames) took 68.3 min alone on this 2-core machine, over issue 12's 60; this one is 8 M.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10, leg
# <= 14 % saturated.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_quick_fast
  parent: skills/walk_thesis_pd_symmetric_scratch
  init_from_parent: true
  change: "from walk_thesis_pd_symmetric_scratch's result (its critic included): velocity_forward weight 2 -> 4, half random goals, 1.5 M frames (walk_thesis_pd_symmetric_fast: 2 M)"
  note: "1.5 M frames, 9.3 min alone on both cores (2026-12-23, AMD EPYC (Zen 3: family 25, model 1), 2 vCPU, nothing else running), seed 0, from walk_thesis_pd_symmetric_scratch's run in the same chain (4.5 M frames, 27.3 min alone; eval seed 1000 0.756 / 0.457 m/s, fell 0/10 and 0/10, where the runs behind policy:walk_thesis_pd, one thread each beside other trainings, gave 0.855-0.865): eval seed 1000 0.865 m/s straight, 0.511 toward random goals, fell 7/10 and 0/10"
  claim: ""
  changes: [curriculum.stages, frames, task.params.goal_mode, task.rewards.velocity_forward.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
frames: 1_500_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
