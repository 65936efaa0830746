# @package _global_
# Skill recipe: skills/walk_thesis_pd_symmetric_far_steady (toward a goal 8 m ahead, fall -300:
# 1.15 m/s straight, fell 0/10, and walking on for the episode 0-2/10 falls where
# policy:walk_thesis_pd falls 10/10; but 5/10 straight falls on low friction, 10/10 on soft ground)
# trained on over randomised ground (randomization=ground: floor friction 0.45-1.1x, contact time
# constant 0.8-3x).
# Target (issue 12): the training physics' >= 1.0 / 0.55 m/s and fell <= 2/10 kept; low_friction
# and soft_contacts >= 80 % of the speeds and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_far_steady_ground
  parent: skills/walk_thesis_pd_symmetric_far_steady
  init_from_parent: true
  change: "from walk_thesis_pd_symmetric_far_steady's result: randomization=ground"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). 2026-12-22, AMD EPYC 2 vCPU, 2.0 M frames, 24.0 min beside one other training, seed 0, from skills/walk_thesis_pd_symmetric_far_steady's run. Seed 7: 1.064 / 0.383 m/s, fell 8/10 and 3/10, walking on 8/10; seed 1000: 1.104 / 0.487, fell 8 / 0, walking on 8/10. Randomised ground fells it in the training physics, as before (walk_thesis_pd_symmetric_ground): not kept"
  claim: ""
  changes: [randomization]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
  gamma: 0.98
  init_from_std: 0.12
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
    distance: 8.0
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -300.0}
  terminations:
    goal_reached: {time_out: true}
