# @package _global_
# Skill recipe: the shipped walk (policy:walk) trained on across the ground and servo variations
# the held-out profiles test (randomization=ground_and_servos: friction, contact softness, tired
# servos; none of the thesis's mass, gain, latency or push noise, which with randomization=robust
# cost the nominal walk: walk_robust fell 6/10). Straight goals only: the held-out falls were in
# the straight walk (strict_servo 7/10, soft_contacts 9/10).
# Target (issue 12, item 4): held-out physics keeping >= 80 % of the speed with at most one extra
# fall in 10, the training physics' >= 0.6 m/s straight and fell <= 1/10 kept.
defaults:
  - override /randomization: ground_and_servos
  - _self_

experiment:
  name: skills/walk_ground_and_servos
  parent: skills/walk
  init_from_parent: false
  change: "from the shipped walk: randomization=ground_and_servos, straight goals, fall -60"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). 3 M frames, 19.6 min beside one or two trainings and a helper: eval seed 1000 (training physics) 0.483 m/s straight, fell 6/10; random goals 0.335, fell 6/10 (the shipped walk there: 0.614 / 0.311, fell 0 and 1): the randomised ground and servos cost the nominal walk as randomization=robust did; not kept"
  claim: ""
  changes: [algo.critic_warmup, curriculum.stages, init_from, randomization, frames, task.rewards]
init_from: policy:walk
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 3_000_000
task:
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -60.0}
