# @package _global_
# Skill recipe: skills/walk_symmetric_arrive trained on as the shipped walk's chain went from
# walk_arrive to walk_smoothest_steady, in one stage: the action rate paid for (-0.01 -> -0.5:
# leg |da| to the 0.10 reference), falls dearer (-30 -> -120) and most goals random (a share of
# 0.2 straight), the symmetry loss kept.
# Target (issue 12): >= 0.6 m/s straight, >= 0.4 m/s toward random goals, fell <= 1/10, leg |da|
# <= 0.10 and <= 14 % saturated; held out >= 80 % of every speed and at most one extra fall in 10.
experiment:
  name: skills/walk_symmetric_steady
  parent: skills/walk_symmetric_arrive
  init_from_parent: true
  change: "from walk_symmetric_arrive's result: action_rate -0.5, fall -120, straight share 0.5 -> 0.2, 2 M frames"
  note: "2 M frames, 18.9 min beside one or two trainings (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_symmetric_arrive's run (init_from=its checkpoint): eval seed 1000 0.775 m/s straight, 0.504 toward random goals, fell 0/10 and 0/10; seed 7 0.779 / 0.463, fell 0 and 0; seed 2 (40) 0.780 / 0.549, fell 0/40 and 0/40; head pitch 9.4-9.5 degrees, leg |da| 0.087-0.088, 0.7-0.8 % saturated. Held out (seed 7): low_friction 0.711 / 0.419 (91 % / 91 %), fell 0 and 0: met; soft_contacts 0.617 / 0.408 (79 % / 88 %), fell 0 and 2: one extra random-goal fall and the straight speed 1 % under the 80 % line, NOT met; strict_servo 0.636 / 0.393 (82 % / 85 %), fell 10/10 and 2/10: NOT met. Seed 2, 40 attempts each: soft_contacts 0.691 / 0.462 (89 % / 84 % of 0.780 / 0.549), fell 0/40 and 4/40: met there; low_friction 0.709 / 0.483, 0 and 0; strict_servo 0.630 / 0.460, fell 40/40 and 9/40 (policy:walk until then: strict 4 and 3, low 0 and 2, soft 10 and 2). Every training-physics target met on seeds 7, 1000 and 2, faster than the walk it replaced and within the smoothness reference: shipped as policy:walk (2026-12-21, night). The chain, -m +experiment/skills=walk_symmetric_steady: 9 M frames, 28.3 + 25.7 + 18.9 = 72.9 min beside one to three other trainings (over the 60-min budget as measured there); timed alone on both cores with seed=3 (2026-12-22, AMD EPYC, nothing else running): 34.8 min wall-clock for the three stages with their evaluations (training 15.8 + 10.8 + 7.7 min), within the 60-min budget. The chain with seed=1 (its last stage 11.1 min alone on both cores): eval seed 1000 0.708 / 0.450, fell 0 and 0; seed 7 0.711 / 0.430, fell 0 and 0; pitch 13.2 degrees, leg |da| 0.064, 0.03 % saturated: every training-physics target met again; held out (seed 7) soft_contacts 0.571 / 0.357 (80 % / 83 %), fell 0 and 1: met; low_friction 0.505 / 0.335 (71 % / 78 %), fell 0 and 2; strict_servo 0.557 / 0.336 (78 % / 78 %), fell 5/10 and 0/10. The chain with seed=3 (the alone run): eval seed 7 0.610 / 0.388, fell 0 and 1 (random goals 0.012 under the 0.4 target); seed 1000 0.614 / 0.416, fell 0 and 1; pitch 6.1-6.4 degrees, leg |da| 0.099, 1.1 % saturated; walking on 0.655 m/s, fell 0/10: straight met, random goals met on seed 1000 only, and 0.17 m/s slower than seed 0"
  claim: ""
  changes: [frames, task.params.fixed_share, task.rewards.action_rate.weight, task.rewards.fall.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.2
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -120.0}
    action_rate: {weight: -0.5}
  terminations:
    goal_reached: {time_out: true}
