# @package _global_
# Diagnostic, not a deployable walk: walk_thesis_pd_direct_ground_steady_soft_capped_then_ground with the
# episode's drawn ground (friction, contact time) in the policy's observation as well as the critic's,
# trained from the same parent. A blind walk goes about a fifth faster on soft ground than on the
# nominal floor; one that knows the floor can pace itself on each: does it then walk 1.0 m/s on the
# nominal floor and keep its feet on the soft one?
# Evaluate it with its randomisation on and the draw pinned to the profile, e.g. soft ground:
#   bezlab-eval checkpoint=<run>/checkpoint.pt randomization.nominal_share=0
#     randomization.contact_time.low=2.5 randomization.contact_time.high=2.5
#     randomization.friction.low=1 randomization.friction.high=1
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_soft_capped_then_ground_oracle
  parent: skills/walk_thesis_pd_direct_ground_steady_soft_only_capped
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_soft_only_capped's result (its critic included, its actor widened at zero weight), on the drawn ground again (a quarter nominal) with the draw in the policy's observation too (task.observations.physics: an oracle, not a deployable walk), as walk_thesis_pd_direct_ground_steady_soft_capped_then_ground but for that"
  note: ""
  claim: ""
  changes: [randomization.nominal_share, randomization.friction, randomization.contact_time, task.observations.physics]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
algo:
  symmetry_coef: 0.0  # no mirror loss, as the parent
  gamma: 0.98  # a shorter horizon, as walk_thesis_pd_symmetric_short
frames: 2_000_000
task:
  observations:
    physics: {}  # the oracle: the episode's drawn friction and softness, appended at zero weight
  critic_observations:
    physics: {}  # the episode's drawn friction and softness, for the critic only
  params:
    goal_mode: mixed
    fixed_share: 0.5
    distance: 8.0  # the straight goal 8 m ahead, as walk_thesis_pd_direct_ground_far_steady
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.1}  # speed past 1.1 m/s earns nothing: spend it on footing
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
