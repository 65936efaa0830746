# @package _global_
# Skill recipe: skills/walk_thesis_pd_clearance_calm_more (0.967-0.987 m/s straight, 0.54-0.65
# toward random goals, 21 % of its leg actions at the bound) trained on straight goals only: can a
# thesis-physics walk average 1.0 m/s over the 2-m attempt at all, its 0.75 s start included
# (docs/physics.md)? A probe of the straight-goal target, not a candidate for shipping (the
# random-goal walk is not trained).
# Target (issue 12): >= 1.0 m/s straight, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_clearance_straight
  parent: skills/walk_thesis_pd_clearance_calm_more
  init_from_parent: true
  change: "from walk_thesis_pd_clearance_calm_more's result: straight goals only (goal_mode fixed), 1.5 M frames"
  note: "1.5 M frames, 8.7 min alone (AMD EPYC, 2 vCPU), from walk_thesis_pd_clearance_calm_more's run (init_from=its checkpoint): eval seed 1000 0.929 m/s straight, 0.455 toward random goals, fell 0/10 and 2/10; seed 7 0.930 / 0.478, fell 0 and 2; leg |da| 0.25, 23 % saturated: trained on straight goals only it walked them 4-6 % slower than its parent (0.967-0.987), not faster. A guess, not measured: every episode now ends at the goal as a time-out, so the critic bootstraps from states past the goal that it has never seen walked through; not kept"
  claim: ""
  changes: [task.params.goal_mode]
init_from: null  # the parent's result (init_from_parent)
frames: 1_500_000
task:
  params:
    goal_mode: fixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -30.0}
    foot_clearance: {weight: 1.0, height: 0.03}
    action_l2: {weight: -0.1}
  terminations:
    goal_reached: {time_out: true}
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
