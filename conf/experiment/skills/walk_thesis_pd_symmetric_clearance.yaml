# @package _global_
# Skill recipe: skills/walk_thesis_pd_symmetric_short (the symmetric thesis-physics walk at gamma
# 0.98) with the swing foot paid for lifting (foot_clearance 1.0: in single support the swing
# sole's lowest corner up to 3 cm), the change that made policy:walk_thesis_pd's chain faster
# (skills/walk_thesis_pd_clearance). A sibling of skills/walk_thesis_pd_symmetric_narrow, from
# the same start.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10, leg
# <= 14 % saturated.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_clearance
  parent: skills/walk_thesis_pd_symmetric_short
  init_from_parent: true
  change: "from walk_thesis_pd_symmetric_short's result: foot_clearance 1.0 (swing foot up to 3 cm), 1.5 M frames"
  note: "1.5 M frames, 16.1 min beside one or two trainings (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_thesis_pd_symmetric_short's run (init_from=its checkpoint, its critic included): eval seed 1000 0.969 m/s straight, 0.559 toward random goals, fell 0/10 and 0/10; pitch 6.0 degrees, leg |da| 0.32, 1.8 % saturated (its sibling walk_thesis_pd_symmetric_narrow, from the same start: 1.029 / 0.585): 2 % faster straight than its start, 6 % slower than the sibling; not kept (held out not measured)"
  claim: ""
  changes: [task.rewards.foot_clearance.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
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
  terminations:
    goal_reached: {time_out: true}
