# @package _global_
# Skill recipe: skills/walk_thesis_pd_arrive (shipped as policy:walk_thesis_pd: 0.83-0.84 m/s
# straight, 0.42-0.52 toward random goals; 2 M more frames of its rewards gained 2 %, a velocity
# reward twice as heavy made it slower, skills/walk_thesis_pd_arrive_fast) trained on without the
# posture penalty (-0.05 x the joints' squared distance from the ready pose): a longer stride
# moves the legs farther from the ready pose, and that term charges for it on every step.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_stride
  parent: skills/walk_thesis_pd_arrive
  init_from_parent: false
  change: "from policy:walk_thesis_pd (walk_thesis_pd_arrive's result): posture -0.05 -> 0, 2 M frames"
  note: "2 M frames, 28.3 min beside one or two trainings (AMD EPYC, one thread each), from policy:walk_thesis_pd: eval seed 1000 0.626 m/s straight, 0.398 toward random goals, fell 0/10 and 0/10, leg |da| 0.30 (policy:walk_thesis_pd: 0.827 / 0.457): slower, like walk_thesis_pd_arrive_fast; not kept (skills/walk_thesis_pd_refine asks whether starting from the shipped policy is what costs the speed). Run again 2026-12-21 from policy:walk_thesis_pd of 2026-12-19 with the critic fitted to it (2 M frames, 33.3 min beside two trainings): eval seed 1000 0.788 / 0.473, fell 1/10 and 0/10, leg |da| 0.31 (skills/walk_thesis_pd_refine, the posture penalty kept, from the same start: 0.844 / 0.483): without the posture penalty the walk is slower under its own critic too; not kept"
  claim: ""
  changes: [init_from, task.rewards.posture.weight]
init_from: policy:walk_thesis_pd
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {max_speed: 1.5}
    alive: {weight: 0.5}
    posture: {weight: 0.0}
    goal_reached: {weight: 0.0}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
