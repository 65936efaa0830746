# @package _global_
# Skill recipe: skills/walk_thesis_pd_symmetric_scratch_ground_grounded_fast (the thesis walk
# learnt from scratch on the drawn ground, charged -4 a step in flight, then paid twice for speed:
# 0.73 m/s straight, 0.25 % of its steps in flight) with the flight charged a quarter as much
# (-1): policy:walk_thesis_pd walks 1.0 m/s with 3.4 % of its steps in flight, so the charge may be
# what holds the stride short. Does the speed come back before the soft-ground falls do?
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_scratch_ground_grounded_fast_freer
  parent: skills/walk_thesis_pd_symmetric_scratch_ground_grounded_fast
  init_from_parent: true
  change: "from walk_thesis_pd_symmetric_scratch_ground_grounded_fast's result (its critic included): airborne weight -4 -> -1, 2 M frames"
  note: ""
  claim: ""
  changes: [task.rewards.airborne.weight]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
algo:
  symmetry_coef: 1.0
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
    airborne: {weight: -1.0}  # both feet off the floor, per control step: a quarter of the parent's
  terminations:
    goal_reached: {time_out: true}
