# @package _global_
# Skill recipe: skills/walk_thesis_pd_direct_ground (the thesis walk learnt from scratch on the
# widening ground without the mirror-symmetry loss: 0.78 m/s straight, no straight fall on soft or
# slippery ground in 10) trained on with walk_thesis_pd_symmetric_fast's change, the one that sped
# up policy:walk_thesis_pd's chain: the forward-velocity reward doubled and half the goals random,
# the ground drawn over its whole range (the parent ended on it).
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_fast
  parent: skills/walk_thesis_pd_direct_ground
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground's result (its critic included): velocity_forward weight 2 -> 4, half random goals, the whole ground drawn from the start, 2 M frames"
  note: ""
  claim: ""
  changes: [curriculum.schedules, curriculum.stages, frames, task.params.goal_mode, task.rewards.velocity_forward.weight]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
algo:
  symmetry_coef: 0.0  # no mirror loss, as the parent
frames: 2_000_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness, for the critic only
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
