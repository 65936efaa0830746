# @package _global_
# Skill recipe: skills/walk_thesis_pd_clearance_short (shipped as policy:walk_thesis_pd: 0.995-1.013
# m/s straight, 18.3 % of its leg actions at their bound) trained on with the squared action paid
# three times as much (action_l2 -0.1 -> -0.3). From an earlier walk of the chain the same step
# (skills/walk_thesis_pd_clearance_calmer) cut the saturated share by a third (23 -> 18 %) for 1 %
# of the straight speed; this walk has that 1 % to spare.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10, and no
# more than 14 % of the leg actions saturated.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_clearance_short_calmer
  parent: skills/walk_thesis_pd_clearance_short
  init_from_parent: true
  change: "from walk_thesis_pd_clearance_short's result: action_l2 -0.1 -> -0.3, 1.5 M frames"
  note: "1.5 M frames, 10.2 min alone on both cores (AMD EPYC, 2 vCPU), from walk_thesis_pd_clearance_short's run (init_from=its checkpoint): eval seed 1000 1.015 m/s straight, 0.524 toward random goals, fell 0/10 and 2/10; seed 7 0.988 / 0.587, fell 0 and 0; seed 2 (40) 1.001 / 0.674, fell 0/40 and 0/40; leg |da| 0.30, 16.7-17.1 % saturated (walk_thesis_pd_clearance_short: 0.995-1.003 / 0.563-0.664, 18.3 %): a tenth fewer saturated actions, still over 14 %, and the straight speed back under 1.0 on one seed; not kept"
  claim: ""
  changes: [task.rewards.action_l2.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  init_from_std: 0.12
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
    action_l2: {weight: -0.3}
  terminations:
    goal_reached: {time_out: true}
