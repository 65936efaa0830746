# @package _global_
# Skill recipe: skills/walk_thesis_pd_symmetric_far_steady (toward a goal 8 m ahead, fall -300:
# 1.15 m/s straight, fell 0/10, walking on 0-2/10 falls; but 0.503 m/s toward random goals on
# seed 7, under the thesis's 0.55) trained on with more random goals, 50 -> 70 % of the episodes.
# Target (issue 12): >= 1.0 / 0.55 m/s, fell <= 2/10, and no fall walking on for the episode.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_far_steady_turning
  parent: skills/walk_thesis_pd_symmetric_far_steady
  init_from_parent: true
  change: "from walk_thesis_pd_symmetric_far_steady's result: random goals on 70 % of the episodes (fixed_share 0.5 -> 0.3)"
  note: "2026-12-22, AMD EPYC 2 vCPU, 2.0 M frames, 23.2 min beside one other training, seed 0, from skills/walk_thesis_pd_symmetric_far_steady's run. Seed 7: 1.158 / 0.529 m/s, fell 2/10 and 1/10, walking on 4/10; seed 1000: 1.152 / 0.578, fell 4 / 0, walking on 2/10. Random goals 0.03 m/s faster, straight falls back: not kept"
  claim: ""
  changes: [task.params.fixed_share]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
  gamma: 0.98
  init_from_std: 0.12
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.3
    distance: 8.0
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -300.0}
  terminations:
    goal_reached: {time_out: true}
