# @package _global_
# Skill recipe: policy:walk_thesis_pd (skills/walk_thesis_pd_symmetric_narrow: 1.02-1.03 m/s
# straight, 3 % saturated) trained on over randomised ground (randomization=ground: floor
# friction and contact softness; physics=low_friction and soft_contacts lie inside its ranges, so
# held out they are in-distribution: say so beside the numbers). Soft ground fells it 10/10.
# Target (issue 12): held out >= 80 % of every speed and at most one extra fall in 10, the
# training-physics walk >= 1.0 / 0.55 m/s.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_ground
  parent: skills/walk_thesis_pd_symmetric_narrow
  init_from_parent: true
  change: "from walk_thesis_pd_symmetric_narrow's result (policy:walk_thesis_pd): randomization=ground (floor friction 0.45-1.1x, contact time 0.8-3x), 1.5 M frames"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). Trained again 2026-12-23 (AMD EPYC Zen 3, 2 vCPU, 1.5 M frames, 17.4 min beside one training, one thread each, seed 0, init_from=policy:walk_thesis_pd) and measured without its randomisation: seed 7 1.003 / 0.548 m/s, fell 0 / 0; seed 1000 1.007 / 0.608, fell 0 / 0; leg |da| 0.33, walking on fell 10/10 as its parent. Held out (seed 7, both inside its draws): low_friction 0.984 / 0.488 (98 % / 89 %), fell 0 / 1 (met); soft_contacts 1.069 / 0.383 (107 % / 70 %), fell 6 / 3 (policy:walk_thesis_pd: 10 / 4; not met). Four fewer straight falls on soft ground than its parent, not yet held: not kept. Before: 1.5 M frames, 17.5 min beside one training and a CI run (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from policy:walk_thesis_pd (init_from=policy:walk_thesis_pd, its critic included): eval seed 1000 1.009 m/s straight, 0.570 toward random goals, fell 4/10 and 0/10, 4.7 % saturated; seed 7 1.034 / 0.478, fell 2/10 and 1/10. Held out (seed 7, in-distribution): soft_contacts 0.878 / 0.151, fell 7/10 and 7/10 (policy:walk_thesis_pd: 0.937 / 0.323, 10/10 and 4/10): three straight soft-ground falls fewer for more falls on the nominal ground and half the random-goal speed on soft ground; not kept"
  claim: ""
  changes: [randomization, algo.init_from_std]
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
