# @package _global_
# Skill recipe: the thesis-physics walk in one run from scratch, with the rewards the three-stage
# chain (walk_thesis_pd -> walk_thesis_pd_fast -> walk_thesis_pd_arrive, 6.5 M frames, 84 min)
# ended on: the goal a time-out (reaching it ends the attempt but keeps the value of walking on),
# no goal bonus, the forward-velocity reward paid up to 1.5 m/s, fall -30, and the thesis's
# curriculum from a straight goal to half straight and half random goals.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10, in one
# command of <= 60 min.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /curriculum: walk_mixed_goal
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct
  parent: skills/walk_thesis_pd
  init_from_parent: false
  change: "walk_thesis_pd from scratch with walk_thesis_pd_arrive's rewards (goal a time-out, cap 1.5 m/s, fall -30), straight then mixed goals, 4.5 M frames"
  note: ""
  claim: ""
  changes: [curriculum.stages, frames, task.rewards.fall.weight, task.rewards.velocity_forward.max_speed, task.terminations.goal_reached.time_out]
frames: 4_500_000
task:
  rewards:
    velocity_forward: {max_speed: 1.5}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
