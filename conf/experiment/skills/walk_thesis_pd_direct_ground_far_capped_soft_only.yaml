# @package _global_
# Diagnostic, not a deployable walk: walk_thesis_pd_direct_ground_far_capped (1.07 m/s, soft ground 4/10
# falls, 18/40 on seed 2) fine-tuned on soft ground alone: every reset draws the contact time 2.5x
# (physics=soft_contacts, 50 ms) and the nominal friction. The question: can a thesis-physics walk
# hold 1.0 m/s on 50 ms ground at all when that is all it meets (then the gap is one policy for both
# floors), or does that ground cap the speed of these stiff drives (then item 4 is out of reach over
# about 0.9 m/s, and the closing note says so)? Read physics=soft_contacts as its training physics.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_far_capped_soft_only
  parent: skills/walk_thesis_pd_direct_ground_far_capped
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_far_capped's result (its critic included), on soft ground alone: contact time 2.5x (physics=soft_contacts) and nominal friction at every reset"
  note: ""
  claim: ""
  changes: [randomization.nominal_share, randomization.friction, randomization.contact_time]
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
    distance: 8.0
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.1}  # speed past 1.1 m/s earns nothing: spend it on footing
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
