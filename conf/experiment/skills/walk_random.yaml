# @package _global_
# Skill recipe: the random-goal walk in the default servos, trained on from the shipped straight
# walk (policy:walk, made by +experiment=skills/walk; its actor and normaliser, a fresh critic).
# Four of five episodes head for a random goal in the 2 x 2 m box (the thesis's random stage),
# one for the straight goal so the straight walk is kept; a fall costs more (-30 -> -60) since
# the straight walk's random-goal falls (5/40 attempts) and stalls near the goal cost the most.
# Target (issue 12): >= 0.4 m/s toward random goals, fell <= 1/10.
experiment:
  name: skills/walk_random
  parent: skills/walk
  init_from_parent: false
  change: "from the shipped walk: 80 % random goals, fall -60"
  note: "the shipped walk (straight then mixed goals, 4 M frames): 0.34 m/s toward random goals over 40 attempts, 5/40 fell"
  claim: ""
  changes: []
init_from: policy:walk
algo:
  critic_warmup: 10       # ten updates (40 k frames) fit the fresh critic before the actor moves
frames: 3_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.2
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -60.0}
