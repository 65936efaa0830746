# @package _global_
# Skill recipe: skills/walk_thesis_pd_arrive (shipped as policy:walk_thesis_pd: 0.83-0.84 m/s
# straight, 0.42-0.52 toward random goals, 1 fall in 60; 2 M more frames of the same rewards
# gained 2 %) trained on with the velocity reward twice as heavy (2 -> 4): beside the alive bonus,
# uprightness and posture terms, speed is paid too little to reach the thesis's 1.0 m/s.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_arrive_fast
  parent: skills/walk_thesis_pd_arrive
  init_from_parent: true
  change: "from walk_thesis_pd_arrive's result: velocity_forward weight 2 -> 4, 2 M frames"
  note: "2 M frames, 36.3 min beside two or three trainings (AMD EPYC, one thread each), from policy:walk_thesis_pd (shipped without its critic: algo.critic_warmup=10 retrained one first): eval seed 1000 0.657 m/s straight, 0.366 toward random goals, fell 0/10 and 1/10, leg |da| 0.29, 13 % saturated (policy:walk_thesis_pd: 0.827 / 0.457, 0 and 0): the heavier velocity reward made the walk slower, not faster; not kept"
  claim: ""
  changes: [algo.critic_warmup, task.rewards.velocity_forward.weight]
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
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    alive: {weight: 0.5}
    goal_reached: {weight: 0.0}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
