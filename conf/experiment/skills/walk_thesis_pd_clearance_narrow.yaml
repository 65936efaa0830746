# @package _global_
# Skill recipe: skills/walk_thesis_pd_clearance_calm_more (0.967-0.987 m/s straight, 0.54-0.65
# toward random goals, no fall in 120 attempts) trained on with the policy's std reset from 0.24
# to 0.12 (algo.init_from_std), its critic kept. bezlab-eval runs the policy's mean; a std of
# 0.24 rad of joint target (at action_scale 0.5), drawn anew every 1/60 s, keeps the trained gait
# one that survives that much noise. With less of it the fall penalty acts on gaits closer to
# the one measured, which may afford a quicker start (docs/physics.md: 0.75 s to cruise).
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_clearance_narrow
  parent: skills/walk_thesis_pd_clearance_calm_more
  init_from_parent: true
  change: "from walk_thesis_pd_clearance_calm_more's result: the policy's std reset to 0.12 (algo.init_from_std), 1.5 M frames"
  note: "1.5 M frames, 23.1 min beside one training (both on two threads; AMD EPYC, 2 vCPU), from walk_thesis_pd_clearance_calm_more's run (the chain's second training, 2026-12-21; init_from=its checkpoint): eval seed 1000 0.982 m/s straight, 0.563 toward random goals, fell 0/10 and 1/10; seed 7 0.983 / 0.551, fell 0 and 0; seed 2 (40) 0.981 / 0.657, fell 0/40 and 1/40; leg |da| 0.29, 20.4 % saturated; the std stayed at 0.12 all run (walk_thesis_pd_clearance_calm_more: 0.967-0.987 / 0.542-0.650, 21 %). Held out (seed 7): low_friction 0.937 / 0.507, fell 0 and 0; soft_contacts 0.411 / 0.368, fell 9/10 and 5/10. From rest toward a goal 5 m ahead (10 robots, seed 7): 0.50 m/s over the first 0.5 s, 1.17-1.20 from 1 s on, 2 m after 2.02 s. Shipped as policy:walk_thesis_pd (2026-12-21): the random-goal target met on all three seeds, 1-2 % short of 1.0 m/s straight, more saturated than the 14 % reference. Trained again with seed=1 (the same start, 10.0 min alone but for a few evaluations): eval seed 1001 0.990 / 0.619, seed 7 0.983 / 0.550, seed 2 (40) 0.994 / 0.665, no fall in 60 and 60, 22.4 % saturated: the gain holds on another training seed"
  claim: ""
  changes: [algo.init_from_std]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  init_from_std: 0.12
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
