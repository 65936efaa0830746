# @package _global_
# Skill recipe: policy:walk_thesis_pd (skills/walk_thesis_pd_symmetric_narrow's result: 1.03 m/s
# straight, 0.55 toward random goals, leg |da| 0.33, 3.2 % saturated) trained on with its actions
# low-passed at 6 Hz before they set the joint targets. The PD drive (kp 100, 2.5 N m) saturates
# 0.025 rad off target, so a target that leads the joint by a little gives the same torque as one
# at the bound: the bang-bang targets buy nothing a smooth one could not. Filtered at 6 Hz as it is,
# the policy's targets move 0.20 per step (from 0.33) and it falls 10/10 straight (at 10 Hz: 0.26,
# fell 2/10); this fine-tune asks it to walk through the filter. bezlab-eval measures smoothness
# on the filtered actions, the ones the servos get.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10, leg
# |da| <= 0.10 (the reference walk's) and <= 14 % saturated.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_filtered
  parent: skills/walk_thesis_pd_symmetric_narrow
  init_from_parent: false
  change: "from policy:walk_thesis_pd (the parent's result): its actions low-passed at 6 Hz (task.action_filter_hz), 1.5 M frames"
  note: "2026-12-24, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 1.5 M frames, 17.1 min beside one training (one thread each, sim.nthread=1; /usr/bin/time), seed 0, from policy:walk_thesis_pd. Eval seed 1000 (the run's own evaluation): 0.860 m/s straight, 0.496 toward random goals, fell 5/10 and 1/10; leg |da| 0.21 on the filtered actions, 2.5 % saturated (policy:walk_thesis_pd, seed 7: 1.031 / 0.549, fell 0 and 0, |da| 0.33, 3.2 %; the same policy filtered at 6 Hz untrained: 0.878 / 0.474, fell 10/10 and 1/10, |da| 0.20): the walk did not learn to walk through the filter in 1.5 M frames, and its targets move no less than the untrained filter's; not kept"
  claim: ""
  changes: [task.action_filter_hz, init_from]
init_from: policy:walk_thesis_pd  # the parent's result
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
  gamma: 0.98
  init_from_std: 0.12
frames: 1_500_000
task:
  action_filter_hz: 6.0  # first-order low-pass of the joint targets' action (alpha 0.47 at 60 Hz)
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
