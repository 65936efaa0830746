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
  note: "2 M frames, 23.6 min beside one or two trainings (AMD EPYC, one thread each), from policy:walk_thesis_pd: eval seed 7 0.827 m/s straight, 0.433 toward random goals, fell 0/10 and 0/10; seed 1000 0.822 / 0.468, fell 0 and 0; seed 2 (40) 0.808 / 0.522, fell 1/40 and 1/40; leg |da| 0.37, 5.0 % saturated (walk_thesis_pd_refine_warm, the same with the saved std ~0.30: seed 7 0.773 / 0.383, seed 1000 0.764 / 0.449; policy:walk_thesis_pd: 0.842 / 0.416, 0.827 / 0.457, seed 2 0.835 / 0.522): the calmer fine-tune wins back what the fresh critic cost, no faster than the walk it started from; not kept"
  claim: ""
  changes: [algo.init_from_std]
init_from: policy:walk_thesis_pd
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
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
