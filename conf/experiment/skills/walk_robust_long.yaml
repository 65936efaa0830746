# @package _global_
# Skill recipe: skills/walk_arrive_robust (the shipped walk fine-tuned 2 M frames under
# randomization=ground_and_servos: held out it fell 3/10 straight on tired servos instead of
# 10/10, still 8/10 on soft contacts, 13 % slower) trained twice as long, with the servos' loop
# gain drawn too (kp x 0.7-1.1: physics=strict_servo's tired servos have kp 15 of 20, which
# ground_and_servos never drew). A privileged critic that read the drawn physics
# (skills/walk_robust_critic) did not help; more practice under the whole range might.
# Target (issue 12, item 4): >= 80 % of every speed and at most one extra fall in 10 held out,
# the training-physics targets kept (>= 0.6 m/s straight, >= 0.4 toward random goals, fell <= 1/10).
defaults:
  - override /randomization: ground_and_servos
  - _self_

experiment:
  name: skills/walk_robust_long
  parent: skills/walk_arrive_robust
  init_from_parent: false
  change: "walk_arrive_robust from policy:walk for 4 M frames instead of 2 M, servo kp drawn x 0.7-1.1"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). 4 M frames, 34.7 min beside one or two trainings (AMD EPYC, one thread each), from policy:walk: training physics, eval seed 1000 0.562 m/s straight, 0.335 toward random goals, fell 1/10 and 2/10; seed 7 0.602 / 0.304, fell 0 and 3. Held out (seed 7, in-distribution): strict_servo 0.413 / 0.219, fell 7/10 and 7/10; soft_contacts 0.527 / 0.257, fell 8/10 and 3/10; low_friction 0.649 / 0.284, fell 0 and 2 (walk_arrive_robust, 2 M frames without the kp draw: 3/10 and 4/10, 8/10 and 5/10): longer and wider randomisation made the walk worse in every physics; not kept"
  claim: ""
  changes: [init_from, algo.critic_warmup, frames, randomization.kp]
init_from: policy:walk
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 4_000_000
randomization:
  kp: {dist: uniform, low: 0.7, high: 1.1}
task:
  params:
    goal_mode: mixed
    fixed_share: 0.3
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -60.0}
  terminations:
    goal_reached: {time_out: true}
