# @package _global_
# Skill recipe: the shipped walk (policy:walk, made by +experiment/skills=walk) trained on so
# that arriving early pays. Reaching the goal ends the episode, so the velocity reward summed over
# an episode is the distance walked whatever the speed, and the alive bonus pays every step on
# the way: toward a goal 0.3-1.4 m away (the random goals) slow paid. Here reaching the goal pays
# a bonus (goal_reached 20) and the alive bonus is small; half the episodes head for a random goal.
# Target (issue 12): >= 0.4 m/s toward random goals, fell <= 1/10, the straight walk kept.
experiment:
  name: skills/walk_goal
  parent: skills/walk
  init_from_parent: false
  change: "from the shipped walk: goal bonus 20, alive 0.5 -> 0.1, half random goals"
  note: "1.5 M frames, 5.7 min: eval seed 1000 0.625 m/s straight, fell 0/10; random goals 0.287 m/s, fell 5/10; the shipped walk on that seed: 0.614 / 0.311, fell 0/10 and 1/10: not kept (the random-goal falls)"
  claim: ""
  changes: [algo.critic_warmup, curriculum.stages, init_from, frames, task.params.goal_mode, task.rewards]
init_from: policy:walk
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 1_500_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {max_speed: 0.7}
    alive: {weight: 0.1}
    goal_reached: {weight: 20.0}
    fall: {weight: -30.0}
