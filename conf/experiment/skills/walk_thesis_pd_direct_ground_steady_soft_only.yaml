# @package _global_
# Diagnostic, not a deployable walk: the shipped walk_thesis_pd_ground (walk_thesis_pd_direct_ground_steady,
# 0.85 m/s; on soft ground 0.975 m/s, fell 1/10) fine-tuned on soft ground alone (every reset 2.5x
# contact time, physics=soft_contacts, nominal friction) toward the 8 m straight goal that sped the
# steady walk to 1.18 m/s (walk_thesis_pd_direct_ground_far_steady). With walk_thesis_pd_direct_ground_far_capped_soft_only
# from the fast side, it asks whether 50 ms ground carries these stiff drives at 1.0 m/s or more.
# Read physics=soft_contacts as its training physics.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_soft_only
  parent: skills/walk_thesis_pd_direct_ground_steady
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady's result (its critic included), on soft ground alone (contact time 2.5x, nominal friction at every reset), the straight goal 8 m ahead"
  note: ""
  claim: ""
  changes: [randomization.nominal_share, randomization.friction, randomization.contact_time, task.params.distance]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.0  # every reset draws
  friction: {low: 1.0, high: 1.0}  # the nominal floor friction
  contact_time: {low: 2.5, high: 2.5}  # 50 ms contacts: physics=soft_contacts, pinned
algo:
  symmetry_coef: 0.0  # no mirror loss, as the parent
  gamma: 0.98  # a shorter horizon, as walk_thesis_pd_symmetric_short
frames: 2_000_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness, for the critic only
  params:
    goal_mode: mixed
    fixed_share: 0.5
    distance: 8.0  # the straight goal 8 m ahead, as walk_thesis_pd_direct_ground_far_steady
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
