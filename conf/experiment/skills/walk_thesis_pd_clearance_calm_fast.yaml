# @package _global_
# Skill recipe: skills/walk_thesis_pd_clearance_calm (0.986-0.991 m/s straight, 0.53-0.64 toward
# random goals, no fall in 120 attempts, 23 % of its leg actions at the bound) trained on with
# the forward-velocity reward 1.5 times as heavy
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_clearance_calm_fast
  parent: skills/walk_thesis_pd_clearance_calm
  init_from_parent: true
  change: "from walk_thesis_pd_clearance_calm's result: velocity_forward weight 4 -> 6, 1.5 M frames"
  note: "1.5 M frames, 9.2 min alone (AMD EPYC, 2 vCPU), from walk_thesis_pd_clearance_calm's run (trained again in the same sweep: seed 1000 0.986 / 0.574): eval seed 1000 0.967 m/s straight, 0.497 toward random goals, fell 0/10 and 1/10; seed 7 0.962 / 0.524, fell 0 and 0; seed 2 (40) 0.965 / 0.598, fell 0/40 and 2/40; leg |da| 0.31, 24 % saturated. Held out (seed 7): low_friction 0.893 / 0.483, fell 0 and 0; soft_contacts 0.411 / 0.234, fell 9/10 and 5/10: paying speed half as much again made it slower (1-2 % straight, 7-13 % toward random goals), more saturated and likelier to fall turning; not kept"
  claim: ""
  changes: [task.rewards.velocity_forward.weight]
init_from: null  # the parent's result (init_from_parent)
frames: 1_500_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {weight: 6.0, max_speed: 1.5}
    fall: {weight: -30.0}
    foot_clearance: {weight: 1.0, height: 0.03}
    action_l2: {weight: -0.1}
  terminations:
    goal_reached: {time_out: true}
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
