# @package _global_
# Skill recipe: skills/walk_thesis_pd_symmetric_ground's result trained 1.5 M frames more on the
# same randomised ground (floor friction 0.45-1.1x, contact time 0.8-3x): after its first 1.5 M
# the soft-ground straight falls went from 10/10 to 6/10 (measured without the randomisation).
# Target (issue 12): held out >= 80 % of every speed and at most one extra fall in 10, the
# training-physics walk >= 1.0 / 0.55 m/s.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_ground_more
  parent: skills/walk_thesis_pd_symmetric_ground
  init_from_parent: true
  change: "from walk_thesis_pd_symmetric_ground's result: 1.5 M frames more on the randomised ground"
  note: "2026-12-23, AMD EPYC (Zen 3) 2 vCPU, 1.5 M frames, 17.7 min beside one training (one thread each), seed 0, from walk_thesis_pd_symmetric_ground's run (init_from=its checkpoint; 3 M frames on the randomised ground in all); evaluated without its randomisation. Seed 7: 1.023 / 0.551 m/s, fell 0 / 1; seed 1000: 1.013 / 0.618, fell 0 / 0; leg |da| 0.34, 4.3-4.5 % saturated; walking on fell 10/10. Held out (seed 7, both inside its draws): low_friction 0.980 / 0.470 (96 % / 85 %), fell 0 / 1 (met); soft_contacts 1.070 / 0.454 (105 % / 82 %), fell 7 / 2 (not met; after the first 1.5 M: 6 / 3). Soft ground's straight falls did not come down with 1.5 M frames more: not kept"
  claim: ""
  changes: []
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
