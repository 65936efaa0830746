# @package _global_
# Skill recipe: skills/walk_thesis_pd_clearance_short (shipped as policy:walk_thesis_pd: 1.00-1.01
# m/s straight, 18 % of its leg actions at the bound) trained on with the thesis's action range
# approached: bezlab's targets stop 0.5 rad from the ready pose, Isaac Gym's at 1.95 rad
# (clipActions 3.9 x actionScale 0.5; docs/physics.md). The walk's saturation is three joints
# resting at +-0.5 rad, a posture the range cuts off. task.action_scale moves 0.5 -> 1.0 over the
# first 1 M frames (the policy rescales its actions as it goes), then stays at 1.0: the same targets
# need half the action, and the policy may place the held joints past 0.5 rad.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10, <= 14 %
# saturated (of the wider range).
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_clearance_short_wide
  parent: skills/walk_thesis_pd_clearance_short
  init_from_parent: true
  change: "from walk_thesis_pd_clearance_short's result: task.action_scale 0.5 -> 1.0 over 1 M frames (the thesis's range is 1.95), 2 M frames"
  note: "2 M frames, 21.0 min beside one or two trainings (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_thesis_pd_clearance_short's run (init_from=its checkpoint): the training return fell from ~175 to ~0-50 as the scale reached 1.0 and stayed there. At its trained scale (1.0): eval seed 7 0.445 m/s straight, 0.414 toward random goals, fell 10/10 and 7/10; seed 1000 0.470 / 0.326, fell 10 and 8; 24.5-25.3 % saturated: the wider range does not unsaturate the walk, the held joints move to the new bound (left hip roll +0.92, left ankle roll -0.93, right hip yaw -0.96 of it), and the gait falls; not kept. (Its end-of-training evaluation read 0.856 / 0.517, fell 1 and 1, 14.0 %: bezlab-eval measured it at the config's 0.5, not the 1.0 it trained with; fixed the same day, evaluation/policy.apply_curriculum)"
  claim: ""
  changes: [curriculum.schedules, frames]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  init_from_std: 0.12
  gamma: 0.98
frames: 2_000_000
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
curriculum:
  schedules:
    - {param: task.action_scale, start: 0.5, end: 1.0, frames: [0, 1000000]}
