# @package _global_
# Skill recipe: policy:walk_thesis_pd (skills/walk_thesis_pd_symmetric_narrow: 1.02-1.03 m/s
# toward the thesis's goal 2 m ahead) trained on toward a goal 8 m ahead. Its training goals were
# all within 2 m (the thesis's goalState [2, 0] and a 2 m box), so it never walked more than about
# 2 s: given a goal 10 m ahead it falls forward after 1.9-6.2 m (10/10, seed 7). The goal 8 m
# ahead on the straight half of the episodes asks for a gait it can keep.
# Target (issue 12): >= 1.0 / 0.55 m/s, fell <= 2/10 toward the 2 m and the random goals, and no
# fall walking on for the whole 10 s episode.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_far
  parent: skills/walk_thesis_pd_symmetric_narrow
  init_from_parent: true
  change: "from walk_thesis_pd_symmetric_narrow's result (policy:walk_thesis_pd): the straight goal 8 m ahead instead of 2 m, 2 M frames"
  note: "2026-12-22, AMD EPYC 2 vCPU, 2.0 M frames, 22.8 min beside one other training, seed 0, from policy:walk_thesis_pd. Seed 7: 1.168 / 0.510 m/s, fell 3/10 and 1/10, walking on for the episode 1.194 m/s, fell 4/10 (policy:walk_thesis_pd: 1.031 / 0.549, fell 0 / 0, walking on 10/10); seed 1000: 1.163 / 0.536, fell 2 / 2, walking on 5/10. Faster and falls less walking on, but more toward the 2 m goal: not kept"
  claim: ""
  changes: [task.params.distance, frames, algo.init_from_std]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
  gamma: 0.98
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
    distance: 8.0
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
