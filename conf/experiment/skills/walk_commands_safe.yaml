# @package _global_
# Skill recipe: goals as commands (as skills/walk_commands) from the shipped walk, with the
# penalties that skills/walk_commands_steady added afterwards there from the first frame: a fall
# costs -200, the action-rate penalty is doubled, the velocity reward stops at 0.6 m/s, and half
# the episodes start with the straight goal. walk_commands (fall -60, cap 0.7, 20 % straight)
# reached 0.36-0.40 m/s toward random goals but fell 3-7 times in 10; stacking the penalties on
# its result kept the falls and lost the straight walk.
# Target (issue 12): >= 0.4 m/s toward random goals, >= 0.6 m/s straight, fell <= 1/10.
experiment:
  name: skills/walk_commands_safe
  parent: skills/walk_commands
  init_from_parent: false
  change: "walk_commands with fall -200, action rate -0.02, velocity cap 0.6 m/s, straight share 0.5 from the start"
  note: "3 M frames, 18.5 min beside one training and a helper: eval seed 1000 0.377 m/s straight, 0.338 random, fell 5/10 and 2/10; seed 7 0.412 / 0.273, fell 0/10 and 5/10: slower than the shipped walk, no fewer falls; not kept. Goals as commands raise the random-goal speed (walk_commands 0.36-0.40) only with falls, and the penalties that stop the falls take the speed"
  claim: ""
  changes: [task.params.fixed_share, task.rewards]
init_from: policy:walk
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 3_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {max_speed: 0.6}
    goal_reached: {weight: 5.0}
    fall: {weight: -200.0}
    action_rate: {weight: -0.02}
  terminations:
    goal_reached: null
  events:
    next_goal: {mode: step, distance: 0.1}
