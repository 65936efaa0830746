# @package _global_
# Skill recipe: the shipped thesis-physics walk (policy:walk_thesis_pd) trained on with goals as
# commands (as skills/walk_commands does for the default servos): a reached goal pays a bonus and
# draws the next random goal around the robot, the episode goes on, so walking fast toward any
# goal pays for the whole 10 s. Half the episodes start with the straight goal.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_commands
  parent: skills/walk_thesis_pd_fast
  init_from_parent: false
  change: "from the shipped thesis-physics walk: goals as commands, goal bonus 5, alive 0.1, velocity cap 1.5 m/s, fall -60"
  note: "3 M frames, 29.7 min beside one or two trainings and a helper: eval seed 1000 0.508 m/s straight, 0.369 random, fell 2/10 and 2/10; seed 7 0.446 / 0.376, fell 1/10 and 1/10 (the shipped walk_thesis_pd: seed 7 0.505 / 0.290, fell 1 and 1; seed 1000 0.53 / 0.29, fell 0 and 1): toward random goals 27-30 % faster, straight 4-12 % slower; not shipped (neither target met, the straight walk lost)"
  claim: ""
  changes: [frames, task.rewards, task.terminations.goal_reached, task.events]
init_from: policy:walk_thesis_pd
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 3_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {max_speed: 1.5}
    alive: {weight: 0.1}
    goal_reached: {weight: 5.0}
    fall: {weight: -60.0}
  terminations:
    goal_reached: null
  events:
    next_goal: {mode: step, distance: 0.1}
