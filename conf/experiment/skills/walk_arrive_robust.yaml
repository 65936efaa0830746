# @package _global_
# Skill recipe: skills/walk_arrive_steady (shipped as policy:walk: 0.66 m/s straight, 0.40-0.48
# toward random goals, no fall in 150 random-goal attempts, but held out its straight walk fell
# 10/10 on tired servos, physics=strict_servo, and 10/10 on soft contacts) trained on with the
# ground and the servos randomised (randomization=ground_and_servos: friction 0.45-1.1, contact
# time constants 0.8-3x, stall torque and no-load speed 0.75-1.05; the held-out profiles lie inside).
# Target (issue 12, item 4): >= 80 % of every speed and at most one extra fall in 10 held out,
# the training-physics targets kept.
defaults:
  - override /randomization: ground_and_servos
  - _self_

experiment:
  name: skills/walk_arrive_robust
  parent: skills/walk_arrive_steady
  init_from_parent: true
  change: "from walk_arrive_steady's result: randomization=ground_and_servos, 2 M frames"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). 2 M frames, 12.7 min beside one or two trainings (AMD EPYC, one thread each), from walk_arrive_steady's run: training physics, eval seed 1000 0.567 m/s straight, 0.381 toward random goals, fell 0/10 and 1/10; seed 7 0.576 / 0.339, fell 0 and 2 (walk_arrive_steady: 0.661-0.667 / 0.398-0.429, no falls): the randomisation costs 13 % of the straight speed. Held out (seed 7, in-distribution): strict_servo 0.433 / 0.272, fell 3/10 and 4/10; low_friction 0.618 / 0.318, fell 0 and 1; soft_contacts 0.554 / 0.283, fell 8/10 and 5/10 (walk_arrive_steady: 10/10 straight falls on strict_servo and on soft_contacts): fewer straight falls on tired servos, not enough anywhere for item 4; not kept"
  claim: ""
  changes: [randomization]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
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
