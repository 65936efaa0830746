# @package _global_
# Skill recipe: skills/walk_symmetric_scratch (the default walk learnt with the mirror-symmetry
# loss from the first update) trained on as skills/walk_arrive trained skills/walk: reaching the
# goal a time-out (bootstrapped) rather than a terminal state, half the episodes toward random
# goals, the symmetry loss kept. Its parent walks upright (head pitch 7 degrees, policy:walk 17)
# and held out fell 0/10 straight on tired servos and 3/10 on soft ground (policy:walk: 4/10 and
# 10/10), but toward random goals it is slow (0.35-0.37 m/s).
# Target (issue 12): >= 0.6 m/s straight, >= 0.4 m/s toward random goals, fell <= 1/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
experiment:
  name: skills/walk_symmetric_arrive
  parent: skills/walk_symmetric_scratch
  init_from_parent: true
  change: "from walk_symmetric_scratch's result: goal_reached a time-out, half the episodes random goals, 3 M frames"
  note: "3 M frames, 25.7 min beside one or two trainings (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_symmetric_scratch's run (init_from=its checkpoint): eval seed 1000 0.766 m/s straight, 0.477 toward random goals, fell 0/10 and 0/10; seed 7 0.775 / 0.451, fell 0 and 0; head pitch 7.7-7.9 degrees, leg |da| 0.140-0.142, 1.2 % saturated, symmetry gap 0.006. Held out (seed 7): soft_contacts 0.780 / 0.437 (101 % / 97 %), fell 1/10 and 0/10: met, the first default-servo walk to stand on soft ground (policy:walk 10/10 straight falls); low_friction 0.751 / 0.355 (97 % / 79 %), fell 0 and 2; strict_servo 0.658 / 0.431 (85 % / 95 %), fell 10/10 and 1/10: the tired servos fell every straight attempt. Rougher than the 0.10 reference: trained on as walk_symmetric_steady. The chain with seed=1 (-m +experiment/skills=walk_symmetric_arrive seed=1; 34.5 + 28.6 min beside one or two trainings and the test suite): eval seed 1000 0.726 / 0.410, fell 0 and 0; seed 7 0.728 / 0.364, fell 0 and 1; pitch 10.5-10.6 degrees, leg |da| 0.106, 0.02 % saturated; held out (seed 7) strict_servo 0.630 / 0.351, fell 0/10 and 1/10; low_friction 0.756 / 0.340, fell 0 and 1; soft_contacts 0.497 / 0.276 (68 % / 76 %), fell 0/10 and 4/10: no straight fall held out on either seed but one (seed 0 on tired servos, 10/10), and which profile costs speed or turning falls changes with the training seed"
  claim: ""
  changes: [curriculum.stages, frames, task.params.goal_mode, task.terminations.goal_reached.time_out]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
frames: 3_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
