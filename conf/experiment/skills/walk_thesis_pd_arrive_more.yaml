# @package _global_
# Skill recipe: skills/walk_thesis_pd_arrive (the goal as a time-out in the thesis physics:
# 0.83 m/s straight and 0.46 toward random goals after 2 M frames, from 0.53 / 0.29, no falls)
# trained on for 2 M more frames with the same rewards: its speed was still rising.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_arrive_more
  parent: skills/walk_thesis_pd_arrive
  init_from_parent: true
  change: "walk_thesis_pd_arrive's run trained on for 2 M more frames, the same rewards"
  note: "2 M frames, 26.4 min beside one training and the test suite (AMD EPYC, one thread each), from walk_thesis_pd_arrive's run: eval seed 1000 0.851 m/s straight, 0.468 toward random goals, fell 0/10 and 0/10; seed 7 0.856 / 0.425, fell 0 and 1; seed 2 (40) 0.858 / 0.496, fell 0/40 and 6/40; leg |da| 0.33 (walk_thesis_pd_arrive: 0.827-0.842 / 0.416-0.522, 1 random-goal fall in 60): 2 % faster straight, more random-goal falls; not shipped. The speed has flattened: 1.0 / 0.55 m/s need something other than more frames of these rewards"
  claim: ""
  changes: [algo.critic_warmup]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 0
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
