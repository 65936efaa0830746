# @package _global_
# Skill recipe: policy:walk_thesis_pd (skills/walk_thesis_pd_symmetric_narrow: 1.02-1.03 m/s
# toward the thesis's goal 2 m ahead) trained on toward a goal 8 m ahead. Its training goals were
# all within 2 m (the thesis's goalState [2, 0] and a 2 m box), so it never walked more than about
# 2 s: given a goal 10 m ahead it falls forward after 1.9-6.2 m (10/10, seed 7). The goal 8 m
# ahead on the straight half of the episodes asks for a gait it can keep; randomised ground beside
# it (randomization=ground), since soft ground fells it the same way, forward, after about 1 m.
# physics=low_friction and soft_contacts lie inside its ranges: in-distribution held out.
# Target (issue 12): >= 1.0 / 0.55 m/s, fell <= 2/10 toward the 2 m and the random goals, and no
# fall walking on for the whole 10 s episode.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_far_ground
  parent: skills/walk_thesis_pd_symmetric_narrow
  init_from_parent: true
  change: "from walk_thesis_pd_symmetric_narrow's result (policy:walk_thesis_pd): the straight goal 8 m ahead instead of 2 m and randomization=ground (floor friction 0.45-1.1x, contact time 0.8-3x), 2 M frames"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). not trained: skills/walk_thesis_pd_symmetric_far_steady_ground (randomization=ground on top of far_steady, fall -300) fell 8/10 toward the 2 m goal (seed 7), so this one, the same ground with the cheaper fall -30, was left untried (2026-12-22)"
  claim: ""
  changes: [task.params.distance, frames, algo.init_from_std, randomization]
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
