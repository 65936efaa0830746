# @package _global_
# Skill recipe: walk_thesis_pd_symmetric_far_steady's change (the straight goal 8 m ahead, falls ten times
# as dear) on the thesis walk learnt on the widening drawn ground with the mirror loss and flight
# charged, sped up and on a shorter horizon (0.80 m/s, a foot always down, three straight falls on soft ground).
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_scratch_ground_grounded_far_steady
  parent: skills/walk_thesis_pd_symmetric_scratch_ground_grounded_short
  init_from_parent: true
  change: "from walk_thesis_pd_symmetric_scratch_ground_grounded_short's result (its critic included): the straight goal 8 m ahead, fall -30 -> -300, 2 M frames"
  note: ""
  claim: ""
  changes: [task.params.distance, task.rewards.fall.weight, frames]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
algo:
  symmetry_coef: 1.0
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
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
    airborne: {weight: -4.0}  # both feet off the floor, per control step
  terminations:
    goal_reached: {time_out: true}
