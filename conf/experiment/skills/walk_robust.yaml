# @package _global_
# Skill recipe: the shipped walk (policy:walk, made by +experiment/skills=walk) trained on across
# physics with randomization=robust (the thesis's randomisation widened to softer/harder contacts,
# friction down to 0.4x, tired servos): its actor and normaliser, a fresh critic fitted alone
# first, half straight and half random goals, the walk recipe's rewards.
# Target (issue 12): held-out physics keeping >= 80 % of the speed with at most one extra fall
# in 10, the training physics' >= 0.6 m/s straight and fell <= 1/10 kept.
defaults:
  - override /randomization: robust
  - _self_

experiment:
  name: skills/walk_robust
  parent: skills/walk
  init_from_parent: false
  change: "from the shipped walk: randomization=robust, half straight and half random goals"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). 2 M frames, 26.5 min beside three trainings: 0.54 m/s straight, fell 6/10, random goals 0.24 m/s, fell 4/10, pitch 10.3 deg (eval seed 1000, training physics); the shipped walk: 0.61 / 0.25 m/s, fell 0/10, 1/10: not kept, the wide randomisation costs the nominal walk"
  claim: ""
  changes: [algo.critic_warmup, curriculum.stages, init_from, randomization, frames, task.params.goal_mode]
init_from: policy:walk
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -30.0}
