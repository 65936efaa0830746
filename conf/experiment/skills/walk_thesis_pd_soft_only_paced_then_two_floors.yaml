# @package _global_
# Diagnostic: walk_thesis_pd_soft_only_paced (policy:walk_thesis_pd trained on soft ground alone, paid up
# to 1.1 m/s and charged past it) on two floors, half the resets nominal, half soft ground, still
# charged: the drawn-ground walk's path (soft alone, then two floors, then the charge), here in two steps.
# physics=soft_contacts is one of its two training floors; low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_soft_only_paced_then_two_floors
  parent: skills/walk_thesis_pd_soft_only_paced
  init_from_parent: true
  change: "from walk_thesis_pd_soft_only_paced' result (its critic included), on two floors: half the resets nominal, half 2.5x contact time"
  note: ""
  claim: ""
  changes: [init_from, randomization.nominal_share]
randomization:
  nominal_share: 0.5  # half the resets keep the nominal floor
  friction: {low: 1.0, high: 1.0}  # the nominal floor friction
  contact_time: {low: 2.5, high: 2.5}  # 50 ms contacts (physics=soft_contacts)
init_from: null  # the parent's result (init_from_parent)
algo:
  symmetry_coef: 1.0
  gamma: 0.98
  init_from_std: 0.12  # as the parent: the std reset to 0.12 at the warm start
frames: 2_000_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness; the critic widened for them, at zero weight
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.1}  # speed past 1.1 m/s earns nothing: spend it on footing
    overspeed: {weight: -8.0, max_speed: 1.1}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 70 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
