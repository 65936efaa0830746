# @package _global_
# Skill recipe: walk_thesis_pd_symmetric_ground_privileged_anneal_nominal_gradual from the walk
# that keeps walking (policy:walk_thesis_pd_far, goal 8 m ahead, fall -300) instead of the 2 m
# dash: policy:walk_thesis_pd falls forward 10/10 when it walks on past its goal, and on a floor
# 1.5x / 2x / 2.5x as soft it falls 3 / 6 / 10 of 10 before reaching it, late in the 2 m.
# physics=low_friction and soft_contacts lie inside the final draws: say so beside their numbers.
# Target (issue 12): held out >= 80 % of every speed and at most one extra fall in 10, the
# training-physics walk >= 1.0 / 0.55 m/s.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_far_ground_gradual
  parent: skills/walk_thesis_pd_symmetric_ground_privileged_anneal_nominal_gradual
  init_from_parent: false
  change: "walk_thesis_pd_symmetric_ground_privileged_anneal_nominal_gradual from policy:walk_thesis_pd_far, toward its 8 m goal and with its fall -300"
  note: "not trained (2026-12-24): policy:walk_thesis_pd_far, its start, falls 10/10 toward its 8 m goal on floors only 1.5x and 2x as soft (sim.contact_solref=[0.03,1.0] and [0.04,1.0]; policy:walk_thesis_pd 3/10 and 6/10 toward 2 m), so the session's slot went to _gradual_cadence, which asks what both walks lack there: a slower cadence"
  claim: ""
  changes: [init_from, task.params.distance, task.rewards.fall.weight]
curriculum:
  schedules:  # the ground's ranges widen from the nominal floor to the whole draw
    - {param: randomization.contact_time.high, start: 1.0, end: 3.0, frames: [0, 1_500_000]}
    - {param: randomization.friction.low, start: 1.0, end: 0.45, frames: [0, 1_500_000]}
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
init_from: policy:walk_thesis_pd_far  # walk_thesis_pd_symmetric_far_steady's result
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  lr_max: 3.0e-4  # the adaptive rate never above its start: a fine-tune moves by small steps
  lr_schedule: linear  # that ceiling falls to lr_min (1e-5) by the last frame
  symmetry_coef: 1.0
  gamma: 0.98
frames: 2_500_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness; the critic widened for them, at zero weight
  params:
    goal_mode: mixed
    fixed_share: 0.5
    distance: 8.0  # the straight goal 8 m ahead: a walk, not a 2 m dash
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -300.0}
  terminations:
    goal_reached: {time_out: true}
