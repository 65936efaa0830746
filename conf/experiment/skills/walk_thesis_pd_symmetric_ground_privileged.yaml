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
  note: "2026-12-23, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 1.5 M frames, 19.4 min beside one training (one thread each, sim.nthread=1), seed 0, from policy:walk_thesis_pd, its plain critic given the draws at zero weight; evaluated without its randomisation. Seed 7: 0.999 / 0.553 m/s, fell 0 / 0; seed 1000: 0.998 / 0.585, fell 0 / 1; leg |da| 0.34; walking on 1.19 m/s, fell 10/10 as its parent. Held out (seed 7, both inside its draws): low_friction 0.923 / 0.482 (92 % / 87 %), fell 2 / 1; soft_contacts 1.065 / 0.480 (107 % / 87 %), fell 4 / 1. Against walk_thesis_pd_symmetric_ground (the same without the draws in its critic: soft_contacts fell 6 / 3, low_friction 0 / 1): two straight falls fewer on soft ground and its random-goal speed kept there, two more on slippery ground; neither held: not kept"
  claim: ""
  changes: [task.critic_observations, init_from]
init_from: policy:walk_thesis_pd  # walk_thesis_pd_symmetric_narrow's result, as the parent's
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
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
