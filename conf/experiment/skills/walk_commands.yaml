# @package _global_
# Skill recipe: the shipped walk (policy:walk, made by +experiment/skills=walk) trained on with
# goals as commands. Reaching a goal used to end the episode, so the velocity reward summed over
# an episode was the distance to the goal whatever the speed (slow paid through the alive bonus).
# Here reaching a goal pays a bonus and draws the next random goal around where the robot stands
# (event next_goal; the goal_reached termination off), so for the whole 10 s episode walking
# toward the goal at any bearing, fast, is what pays. One episode in five starts with the straight
# goal. bezlab-eval still measures the thesis's attempt (it ends at the first goal).
# Target (issue 12): >= 0.4 m/s toward random goals, fell <= 1/10, the straight walk kept.
experiment:
  name: skills/walk_commands
  parent: skills/walk
  init_from_parent: false
  change: "from the shipped walk: goals as commands (a reached goal draws the next, the episode goes on), goal bonus 5, fall -60"
  note: "3 M frames, 18.3 min beside one training and a helper: eval seed 1000 0.491 m/s straight, 0.399 random, fell 3/10 and 6/10; seed 7 0.446 / 0.361, fell 7/10 and 5/10 (the shipped walk on seed 7: 0.615 / 0.246, fell 0 and 1): faster toward random goals, but falls; not kept, trained on by skills/walk_commands_steady"
  claim: ""
  changes: [algo.critic_warmup, curriculum.stages, frames, init_from, task.params.goal_mode, task.params.fixed_share, task.rewards, task.terminations.goal_reached, task.events]
init_from: policy:walk
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 3_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.2
  rewards:
    velocity_forward: {max_speed: 0.7}
    goal_reached: {weight: 5.0}
    fall: {weight: -60.0}
  terminations:
    goal_reached: null
  events:
    next_goal: {mode: step, distance: 0.1}
