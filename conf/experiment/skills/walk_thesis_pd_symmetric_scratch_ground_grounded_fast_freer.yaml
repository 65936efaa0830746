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
  note: "2026-12-24, AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, seed 0, from the parent's seed-0 run: the training diverged at 1.67 M of 2.0 M frames (the update's KL 0.02-0.03 to iteration 408, then 0.17, 1.9, 3.3 and up to 15 within 16 iterations at a learning rate of about 9e-5) and stopped itself at a non-finite gradient norm at 1.74 M frames (7.6 min). Its last checkpoint (1.72 M frames, already diverging) on seed 7: 0.731 / 0.445 m/s, fell 0 and 1; seed 1000: 0.758 / 0.430, fell 1 and 1; low_friction 0.720 / 0.407, fell 1 and 0; soft_contacts 0.471 / 0.374, fell 4/10 and 1/10. Not kept; the divergence, the second of the day (kick_thesis_pd_ground_privileged_anneal_nominal_gradual_narrow seed 3), is not understood"
  claim: ""
  changes: [task.rewards.airborne.weight]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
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
