# @package _global_
# Skill recipe: walk_thesis_pd_symmetric_ground (policy:walk_thesis_pd on randomised ground, 1.5 M
# frames: soft_contacts still fells 6/10 straight) with the episode's drawn ground in the critic's
# observation (critic_observations.physics), the policy's unchanged: the critic of
# policy:walk_thesis_pd widened for the draws at zero weight, so it starts valuing as before. The
# same change took the default-servo kick's soft-ground falls from 6/10 to 3/10
# (skills/kick_from_thesis_pd_tired_worn_ground_privileged).
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): held out >= 80 % of every speed and at most one extra fall in 10, the
# training-physics walk >= 1.0 / 0.55 m/s.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_ground_privileged
  parent: skills/walk_thesis_pd_symmetric_ground
  init_from_parent: false
  change: "walk_thesis_pd_symmetric_ground with the drawn ground in its critic (policy:walk_thesis_pd's critic widened for it)"
  note: ""
  claim: ""
  changes: [task.critic_observations, init_from]
init_from: policy:walk_thesis_pd  # walk_thesis_pd_symmetric_narrow's result, as the parent's
algo:
  symmetry_coef: 1.0
  gamma: 0.98
frames: 1_500_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness; the critic widened for them, at zero weight
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
