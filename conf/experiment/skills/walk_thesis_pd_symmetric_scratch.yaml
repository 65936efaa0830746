# @package _global_
# Skill recipe: skills/walk_thesis_pd_direct (the thesis-physics walk from scratch, the start of
# policy:walk_thesis_pd's chain) learnt with the mirror-symmetry loss from the first frame.
# Fine-tuning the finished walk with the loss (walk_thesis_pd_symmetric) made the policy
# mirror-equivariant but kept its lopsided posture (left hip roll and ankle roll, right hip yaw
# held at the bounds, 18.5 % saturated); in the default servos the loss from scratch gave an
# upright walk (walk_symmetric_scratch). The loss is the only change from walk_thesis_pd_direct.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10, leg
# |da| <= 0.10 and <= 14 % saturated.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /curriculum: walk_mixed_goal
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_scratch
  parent: skills/walk_thesis_pd_direct
  init_from_parent: false
  change: "walk_thesis_pd_direct with the mirror-symmetry loss (algo.symmetry_coef 1), from scratch"
  note: "4.5 M frames, 90.9 min beside one to three other trainings and paused 12 min for a CI run (one thread, sim.nthread=1; AMD EPYC, 2 vCPU), from scratch: eval seed 7 0.882 m/s straight, 0.467 toward random goals, fell 0/10 and 0/10; seed 1000 0.865 / 0.511, fell 0 and 0; head pitch 3.5-3.8 degrees, leg |da| 0.36, 0.6-0.9 % saturated. Its control walk_thesis_pd_direct (the same recipe without the loss): 0.872 / 0.452 and 0.866 / 0.468, 7 % saturated, and the chain from it ended at 18 % (policy:walk_thesis_pd, three joints held at the bounds). The same speed at an eighth of the saturation: the lopsided posture was learnt, not needed. Held out (seed 7): low_friction 0.857 / 0.408 (97 % / 87 %), fell 0 and 1: met; soft_contacts 0.366 / 0.339, fell 9/10 and 4/10: not met. Trained again on 2026-12-22 with the same command (45.9 min beside one training, one thread each; AMD EPYC): seed 1000 0.855 / 0.505, fell 0 and 0, head pitch 3.3 degrees, 0.7 % saturated. Under the 1.0 / 0.55 thesis-physics targets: the start of a chain (walk_thesis_pd_direct_fast's stages from here), not shipped"
  claim: ""
  changes: [algo.symmetry_coef]
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
frames: 4_500_000
task:
  rewards:
    velocity_forward: {max_speed: 1.5}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
