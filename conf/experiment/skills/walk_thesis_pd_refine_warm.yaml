# @package _global_
# Skill recipe: skills/walk_thesis_pd_refine (the shipped thesis-physics walk trained on with its
# own rewards from the shipped policy: at 1.2 M frames it walked 0.65 m/s straight instead of
# 0.83, where the same frames from its run, critic included, gave 0.85) with the fresh critic
# trained alone six times as long: 10 updates of value-only training are 40 k frames, less
# than one 10 s episode per robot, for a value with a 100-step horizon.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_refine_warm
  parent: skills/walk_thesis_pd_refine
  init_from_parent: false
  change: "walk_thesis_pd_refine with the fresh critic trained alone for 60 updates (240 k frames) instead of 10"
  note: "2 M frames, 22.7 min beside one training (AMD EPYC, one thread each), from policy:walk_thesis_pd: eval seed 1000 0.764 m/s straight, 0.449 toward random goals, fell 0/10 and 0/10; seed 7 0.773 / 0.383, fell 0 and 0; leg |da| 0.38 (0.689 / 0.337, fell 2 and 2, at 0.75 M frames; walk_thesis_pd_refine with 10 critic-only updates: 0.680 / 0.429; policy:walk_thesis_pd: 0.827-0.842 / 0.416-0.457): the longer warm-up wins back part of what the fresh critic costs, not all of it; not kept"
  claim: ""
  changes: [algo.critic_warmup]
init_from: policy:walk_thesis_pd
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 60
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
