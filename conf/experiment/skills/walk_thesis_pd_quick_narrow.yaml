# @package _global_
# Skill recipe: skills/walk_thesis_pd_symmetric_narrow in 1 M frames instead of 1.5 M, from
# walk_thesis_pd_quick_short: the end of the 8 M-frame chain
# (`bezlab-train -m +experiment/skills=walk_thesis_pd_quick_narrow` trains all four stages).
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10, leg
# <= 14 % saturated.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_quick_narrow
  parent: skills/walk_thesis_pd_quick_short
  init_from_parent: true
  change: "from walk_thesis_pd_quick_short's result: the policy's std reset to 0.12 (walk_thesis_pd_symmetric_narrow: 1.5 M frames)"
  note: "1 M frames, 6.1 min alone (2026-12-23, AMD EPYC (Zen 3: family 25, model 1), 2 vCPU, nothing else running), seed 0, from walk_thesis_pd_quick_short's run; the chain (`bezlab-train -m +experiment/skills=walk_thesis_pd_quick_narrow seed=0`, 8 M frames) took 49.5 min wall-clock with its evaluations: within 60 min. Eval seed 1000 0.885 / 0.520 m/s, fell 0/10 and 0/10; seed 7 0.865 / 0.495, fell 0 and 0; leg |da| 0.26, 16.8 % saturated. Held out (seed 7): low_friction 0.840 / 0.455 (97 % / 92 %), fell 1 and 0: met; soft_contacts 0.909 / 0.181, fell 9/10 and 6/10: not met. Under 1.0 m/s: not shipped. The 9.5 M chain from the same first stage the same day (walk_thesis_pd_symmetric_narrow, its last three stages 31.0 min alone, about 58.5 min in all) ended at 0.936 / 0.510 on seed 7, also under: this first stage was the slow one (0.756 against 0.855-0.865), and the shortened stages cost 0.07 m/s of the 9.5 M chain's"
  claim: ""
  changes: [algo.init_from_std]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
  gamma: 0.98
  init_from_std: 0.12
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
