# @package _global_
# Skill recipe: skills/walk_thesis_pd_clearance_narrow (policy:walk_thesis_pd since 2026-12-21:
# 0.98 m/s straight, 0.55-0.66 toward random goals, leg |da| 0.29 and 20 % saturated against issue
# 12's 0.10 / 14 % reference) trained on with the action-rate penalty the thesis task leaves at 0
# set to -0.2: in the default servos -0.2 then -0.5 took policy:walk from 0.15 to 0.08
# (skills/walk_smoother, skills/walk_smoothest...), in the thesis kick -0.4 halved it.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10, leg
# |da| <= 0.10 and <= 14 % saturated.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_smooth
  parent: skills/walk_thesis_pd_clearance_narrow
  init_from_parent: true
  change: "from walk_thesis_pd_clearance_narrow's result (policy:walk_thesis_pd): action_rate 0 -> -0.2, 1.5 M frames"
  note: "1.5 M frames, 15.0 min beside the test suite (one thread, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_thesis_pd_clearance_narrow's run (policy:walk_thesis_pd; init_from=its checkpoint): eval seed 1000 0.985 m/s straight, 0.568 toward random goals, fell 0/10 and 0/10; seed 7 0.977 / 0.541, fell 0 and 0; seed 2 (40) 0.985 / 0.648, fell 0/40 and 0/40; leg |da| 0.27, 20.6-21.1 % saturated (narrow: 0.29, 20.4 %): the penalty took 63 of an episode's ~330 of velocity reward and smoothed the legs by a fifteenth; the stiff PD drive's bang-bang actions stay (a fifth at their bound); not kept"
  claim: ""
  changes: [task.rewards.action_rate.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  init_from_std: 0.12  # as its parent: the policy's std, already 0.12, stays there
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
    action_rate: {weight: -0.2}
  terminations:
    goal_reached: {time_out: true}
