# @package _global_
# Skill recipe: skills/walk_arrive (the goal as a time-out: 0.66 m/s straight, 0.42-0.44 m/s
# toward random goals, but 8 falls in 90 random-goal attempts, all turning toward goals 100-160
# degrees off its heading) trained on with a fall costing twice as much (-30 -> -60) and more
# turning practice (70 % random goals instead of 50 %).
# Target (issue 12): >= 0.4 m/s toward random goals, >= 0.6 m/s straight, fell <= 1/10.
experiment:
  name: skills/walk_arrive_steady
  parent: skills/walk_arrive
  init_from_parent: true
  change: "from walk_arrive's result: fall -30 -> -60, random-goal share 0.5 -> 0.7, 2 M frames"
  note: ""
  claim: ""
  changes: [algo.critic_warmup, frames, task.params.fixed_share, task.rewards.fall.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  critic_warmup: 0
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.3
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -60.0}
  terminations:
    goal_reached: {time_out: true}
