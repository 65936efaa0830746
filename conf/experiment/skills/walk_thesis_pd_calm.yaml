# @package _global_
# Skill recipe: skills/walk_thesis_pd_refine_warm with the policy's std reset to 0.1 at the start
# (the shipped walk explores with std ~0.30 before the tanh, 0.15 rad of joint target at action
# scale 0.5, drawn anew each 1/60 s step). bezlab-eval runs the policy deterministically (its mean);
# with less noise in training, PPO tunes the gait closer to the one that is measured, and a fast gait
# need not survive as much shaking.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_calm
  parent: skills/walk_thesis_pd_refine_warm
  init_from_parent: false
  change: "walk_thesis_pd_refine_warm with the policy's std reset to 0.1 (algo.init_from_std)"
  note: ""
  claim: ""
  changes: [algo.init_from_std]
init_from: policy:walk_thesis_pd
algo:
  critic_warmup: 60
  init_from_std: 0.1
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {max_speed: 1.5}
    alive: {weight: 0.5}
    goal_reached: {weight: 0.0}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
