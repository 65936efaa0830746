# @package _global_
# Skill recipe: skills/walk_thesis_pd_symmetric_short in 1 M frames instead of 1.5 M, from
# walk_thesis_pd_quick_fast (the shortened chain to policy:walk_thesis_pd's recipe, 8 M frames).
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10, leg
# <= 14 % saturated.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_quick_short
  parent: skills/walk_thesis_pd_quick_fast
  init_from_parent: true
  change: "from walk_thesis_pd_quick_fast's result: gamma 0.99 -> 0.98, 1 M frames"
  note: "1 M frames, 6.4 min alone (2026-12-23, AMD EPYC (Zen 3: family 25, model 1), 2 vCPU, nothing else running), seed 0, from walk_thesis_pd_quick_fast's run: eval seed 1000 0.860 / 0.520 m/s, fell 0/10 and 0/10"
  claim: ""
  changes: [algo.gamma, frames]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
  gamma: 0.98
frames: 1_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
