# @package _global_
# Skill recipe: the random-goal walk in the default servos, trained on from the shipped straight
# walk (policy:walk, made by +experiment/skills=walk; its actor and normaliser, a fresh critic).
# Four of five episodes head for a random goal in the 2 x 2 m box (the thesis's random stage),
# one for the straight goal so the straight walk is kept; a fall costs more (-30 -> -60) since
# the straight walk's random-goal falls (5/40 attempts) and stalls near the goal cost the most.
# Target (issue 12): >= 0.4 m/s toward random goals, fell <= 1/10.
experiment:
  name: skills/walk_random
  parent: skills/walk
  init_from_parent: false
  change: "from the shipped walk: 80 % random goals, fall -60"
  note: "3 M frames, 30 min beside three other trainings: random goals 0.335 m/s, fell 0/10, straight 0.482 m/s, fell 0/10 (eval seed 1000); the shipped walk on the same seed: 0.311 / 0.614 m/s, 0/10 falls; not kept (target not met, straight walk lost)"
  claim: ""
  changes: [algo.critic_warmup, curriculum.stages, frames, init_from, task.params.fixed_share, task.params.goal_mode, task.rewards.fall.weight]
init_from: policy:walk
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10       # ten updates (40 k frames) fit the fresh critic before the actor moves
frames: 3_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.2
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -60.0}
