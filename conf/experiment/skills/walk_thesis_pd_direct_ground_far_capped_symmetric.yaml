# @package _global_
# Skill recipe: walk_thesis_pd_direct_ground_far_capped (1.07 m/s straight, 0.38-0.45 toward random goals)
# with the mirror-symmetry loss switched on: policy:walk_thesis_pd, trained with it, turns to random
# goals at 0.55-0.67 m/s; learnt from scratch with the loss this walk hopped on both feet, but the
# finished walk alternates already: does the loss even out its turns?
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_far_capped_symmetric
  parent: skills/walk_thesis_pd_direct_ground_far_capped
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_far_capped's result (its critic included): the mirror-symmetry loss on (algo.symmetry_coef 0 -> 1)"
  note: ""
  claim: ""
  changes: [algo.symmetry_coef]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
algo:
  symmetry_coef: 1.0  # the mirror loss on (as walk_thesis_pd's chain): the mirrored state gets the mirrored action
  gamma: 0.98  # a shorter horizon, as walk_thesis_pd_symmetric_short
frames: 2_000_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness, for the critic only
  params:
    goal_mode: mixed
    fixed_share: 0.5
    distance: 8.0
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.1}  # speed past 1.1 m/s earns nothing: spend it on footing
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
