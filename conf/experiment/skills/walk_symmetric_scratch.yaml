# @package _global_
# Skill recipe: skills/walk (the default walk from scratch) with the mirror-symmetry loss from
# the first update (algo.symmetry_coef, bezlab.objectives.symmetry): a gait both legs share from
# the start, instead of one made lopsided first and evened out later (skills/walk_symmetric).
# Target (issue 12): >= 0.6 m/s straight, >= 0.4 m/s toward random goals, fell <= 1/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /curriculum: walk_mixed_goal
  - _self_

experiment:
  name: skills/walk_symmetric_scratch
  parent: skills/walk
  init_from_parent: false
  change: "skills/walk with the symmetry loss 1.0"
  note: "4 M frames, 28.3 min beside one or two trainings (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU): eval seed 1000 0.572 m/s straight, 0.373 toward random goals, fell 0/10 and 0/10; seed 7 0.557 / 0.346, fell 0 and 0; head pitch 7.0 degrees (policy:walk 17, the thesis 6), leg |da| 0.128, 0.2-0.3 % saturated. Held out (seed 7): strict_servo 0.428 / 0.285, fell 0/10 and 4/10; low_friction 0.529 / 0.238, fell 0 and 2; soft_contacts 0.648 / 0.209, fell 3/10 and 3/10 (policy:walk: strict 4 and 3, soft 10 and 2). Its control, skills/walk rerun the same day with the same seed (21.0 min): seed 1000 0.547 / 0.350, fell 0 and 2; seed 7 0.555 / 0.350, fell 0 and 2; pitch 11.2-11.3 degrees, leg |da| 0.17, 0.1 % saturated; held out (seed 7) strict_servo 0.473 / 0.359, fell 0 and 5; low_friction 0.539 / 0.338, fell 1 and 2; soft_contacts 0.609 / 0.394, fell 10/10 and 4/10: with the symmetry loss the same recipe walks upright, smoother, and 3/10 instead of 10/10 straight falls on soft ground (one training seed each). Trained again with seed=1 (34.5 min beside two trainings and the test suite): seed 1000 0.623 / 0.317, fell 0 and 1; seed 7 0.620 / 0.313, fell 0 and 1; pitch 17.8-17.9 degrees (not upright this time), leg |da| 0.090, 0 % saturated; held out (seed 7) strict_servo 0.491 / 0.253, fell 1 and 2; low_friction 0.609 / 0.273, fell 0 and 1; soft_contacts 0.566 / 0.350, fell 1/10 and 1/10: the soft-ground straight falls stay few (1/10 and 3/10 over the two seeds, the control's 10/10), the upright posture does not reproduce. Upright and fewer straight falls held out, but slow toward random goals: trained on as walk_symmetric_arrive"
  claim: ""
  changes: [algo.symmetry_coef]
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
frames: 4_000_000
task:
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -30.0}
