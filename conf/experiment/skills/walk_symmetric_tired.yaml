# @package _global_
# Skill recipe: skills/walk_symmetric_arrive (0.77 m/s straight; held out it stands on soft
# ground, but on tired servos, physics=strict_servo, it fell 10/10 straight) trained on with the
# ground and the servos randomised (randomization=ground_and_servos: floor friction 0.45-1.1,
# contact time constants 0.8-3x, stall torque and no-load speed 0.75-1.05; the held-out
# profiles lie inside these ranges, so they are in-distribution: say so beside their numbers).
# Target (issue 12): >= 0.6 m/s straight, >= 0.4 m/s toward random goals, fell <= 1/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /randomization: ground_and_servos
  - _self_

experiment:
  name: skills/walk_symmetric_tired
  parent: skills/walk_symmetric_arrive
  init_from_parent: true
  change: "from walk_symmetric_arrive's result: randomization=ground_and_servos, 2 M frames"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). 2 M frames, 18.7 min beside one or two trainings (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_symmetric_arrive's run (init_from=its checkpoint): eval seed 1000 0.647 m/s straight, 0.344 toward random goals, fell 0/10 and 1/10; seed 7 0.642 / 0.239, fell 0 and 3; leg |da| 0.14, 0.4 % saturated. Held out (seed 7, all three in-distribution): strict_servo 0.495 / 0.289, fell 0/10 and 2/10 (its parent: 10/10 and 1/10); low_friction 0.625 / 0.220, fell 0 and 3; soft_contacts 0.472 / 0.043, fell 3/10 and 7/10: the tired servos' straight falls gone, for a nominal walk 17 % slower straight and half as fast toward random goals, as with the earlier walks; not kept"
  claim: ""
  changes: [frames, randomization]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
