# @package _global_
# Diagnostic, not a deployable walk: walk_thesis_pd_direct_ground_far_capped (1.07 m/s, soft ground 4/10
# falls) with the episode's drawn ground (friction, contact time) in the policy's observation as well
# as the critic's, as kick_thesis_pd_ground_oracle. The robot can measure neither; the question is
# whether a thesis-physics walk over 1.0 m/s that knows the floor keeps its feet on soft ground at all
# (then an estimate from the joints' history is the way), or falls there whatever it knows (then the
# gait itself must change).
# Evaluate it with its randomisation on and the draw pinned to the profile, e.g. soft ground:
#   bezlab-eval checkpoint=<run>/checkpoint.pt randomization.nominal_share=0
#     randomization.contact_time.low=2.5 randomization.contact_time.high=2.5
#     randomization.friction.low=1 randomization.friction.high=1
# (a 2.5x draw is physics=soft_contacts: tests/test_randomization.py).
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_far_capped_oracle
  parent: skills/walk_thesis_pd_direct_ground_far_capped
  init_from_parent: true
  change: "walk_thesis_pd_direct_ground_far_capped with the drawn ground in the policy's observation too (task.observations.physics: an oracle, not a deployable walk)"
  note: ""
  claim: ""
  changes: [task.observations.physics]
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
    distance: 8.0
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.1}  # speed past 1.1 m/s earns nothing: spend it on footing
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
