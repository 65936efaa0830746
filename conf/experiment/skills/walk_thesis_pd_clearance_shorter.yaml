# @package _global_
# Skill recipe: skills/walk_thesis_pd_clearance_short (shipped as policy:walk_thesis_pd: gamma
# 0.98, 0.995-1.013 m/s straight, 0.56-0.72 toward random goals) trained on with a horizon shorter
# again (gamma 0.98 -> 0.97: 33 control steps, 0.55 s at 60 Hz). Going from 0.99 to 0.98 raised
# the cruise from 1.17-1.20 to 1.24-1.27 m/s: is there more, and does it last?
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_clearance_shorter
  parent: skills/walk_thesis_pd_clearance_short
  init_from_parent: true
  change: "from walk_thesis_pd_clearance_short's result: gamma 0.98 -> 0.97, 1.5 M frames"
  note: "1.5 M frames, 16.4 min beside one or two trainings (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_thesis_pd_clearance_short's run (init_from=its checkpoint): eval seed 1000 1.008 m/s straight, 0.585 toward random goals, fell 0/10 and 0/10; seed 7 1.027 / 0.576, fell 0 and 0; seed 2 (40) 1.015 / 0.691, fell 0/40 and 1/40; leg |da| 0.29, 21.7-22.0 % saturated (walk_thesis_pd_clearance_short: 0.995-1.003 / 0.563-0.664 on the same seeds, 18.3 %): about 1 % faster, every seed over 1.0, and a fifth more saturated actions; not shipped (policy:walk_thesis_pd stays _short, the smoother of the two)"
  claim: ""
  changes: [algo.gamma]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  init_from_std: 0.12
  gamma: 0.97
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
