# @package _global_
# Skill recipe: skills/walk_symmetric_worn (policy:walk over worn servos) trained on with half
# the goals straight ahead (a fifth before). On tired servos (physics=strict_servo) it fell in
# 8/10 straight attempts but 1/10 toward random goals, the falls coming as the straight walk
# speeds up: the straight walk is where the servos' reserve runs out, and the rarer case in
# training. Target (issue 12): strict_servo >= 80 % of the speeds, at most one extra fall in 10,
# the training-physics walk >= 0.6 / 0.4 m/s.
defaults:
  - override /randomization: worn_servos
  - _self_

experiment:
  name: skills/walk_symmetric_worn_straight
  parent: skills/walk_symmetric_worn
  init_from_parent: true
  change: "from walk_symmetric_worn's result: half the goals straight (fixed_share 0.2 -> 0.5), 2 M frames"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). 2 M frames, 12.1 min beside one training (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_symmetric_worn's run (init_from=its checkpoint): eval seed 1000 0.682 m/s straight, 0.391 toward random goals, fell 0/10 and 0/10; seed 7 0.673 / 0.401, fell 0 and 0; leg |da| 0.083, 0.8 % saturated. Held out (seed 7, in-distribution): strict_servo 0.480 / 0.320 (71 % / 80 %), fell 2/10 and 4/10 (walk_symmetric_worn: 8 and 1); soft_contacts 0.757 / 0.378, fell 7/10 and 0/10. More straight goals moved the tired-servo falls from the straight attempts to the random ones (10 falls in 20 before, 6 now) and slowed the tired straight walk to 71 %; not kept"
  claim: ""
  changes: [task.params.fixed_share]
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
    fall: {weight: -120.0}
    action_rate: {weight: -0.5}
  terminations:
    goal_reached: {time_out: true}
