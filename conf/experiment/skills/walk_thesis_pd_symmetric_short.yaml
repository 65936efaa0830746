# @package _global_
# Skill recipe: skills/walk_thesis_pd_symmetric_fast (the symmetric thesis-physics walk with the
# velocity reward doubled) with the shorter horizon that took policy:walk_thesis_pd's chain over
# 1.0 m/s (skills/walk_thesis_pd_clearance_short: gamma 0.99 -> 0.98, 0.83 s at 60 Hz).
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10, leg
# <= 14 % saturated.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_short
  parent: skills/walk_thesis_pd_symmetric_fast
  init_from_parent: true
  change: "from walk_thesis_pd_symmetric_fast's result: gamma 0.99 -> 0.98, 1.5 M frames"
  note: "1.5 M frames, 15.2 min beside one training (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_thesis_pd_symmetric_fast's run (init_from=its checkpoint, its critic included): eval seed 1000 0.951 m/s straight, 0.557 toward random goals, fell 1/10 and 0/10; seed 7 0.950 / 0.529, fell 0 and 0; head pitch 6.7-6.9 degrees, leg |da| 0.33, 2.8-2.9 % saturated. Held out (seed 7): low_friction 0.931 / 0.426 (98 % / 81 %), fell 0 and 2; soft_contacts 0.847 / 0.203, fell 8/10 and 6/10. 4-6 % faster than walk_thesis_pd_symmetric_fast, under 1.0 m/s straight"
  claim: ""
  changes: [algo.gamma, frames]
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
  terminations:
    goal_reached: {time_out: true}
