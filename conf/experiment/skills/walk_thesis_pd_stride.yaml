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
  note: ""
  claim: ""
  changes: [init_from, task.rewards.posture.weight]
init_from: policy:walk_thesis_pd
algo:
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
