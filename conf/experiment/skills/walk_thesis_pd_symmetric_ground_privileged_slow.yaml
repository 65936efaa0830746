# @package _global_
# Skill recipe: walk_thesis_pd_symmetric_ground_privileged (policy:walk_thesis_pd on randomised
# ground with the draws in its critic: soft_contacts fell it 4/10 straight, low_friction 2/10) with
# the learning rate never above its start (algo.lr_max 3e-4), the change that made the default-servo
# kick hold every held-out profile (skills/kick_from_thesis_pd_tired_worn_ground_privileged_slow).
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): held out >= 80 % of every speed and at most one extra fall in 10, the
# training-physics walk >= 1.0 / 0.55 m/s.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_ground_privileged_slow
  parent: skills/walk_thesis_pd_symmetric_ground_privileged
  init_from_parent: false
  change: "walk_thesis_pd_symmetric_ground_privileged with the learning rate capped at its start (lr_max 3e-4)"
  note: "2026-12-24, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 1.5 M frames, 22.6 min beside one training (one thread each, sim.nthread=1; /usr/bin/time), seed 0, from policy:walk_thesis_pd, its critic given the draws at zero weight; evaluated without its randomisation. Seed 7: 0.982 m/s straight, 0.539 toward random goals, fell 0/10 and 1/10; seed 1000: 0.969 / 0.582, fell 2 / 0; leg |da| 0.31. Held out (seed 7, both inside its draws): low_friction 0.937 / 0.496, fell 0 / 0; soft_contacts 1.036 / 0.456 (85 % toward random goals), fell 5 / 2 (the parent: 4 / 1): slippery ground held, soft ground not, and the walk 2 % under 1.0 m/s; not kept"
  claim: ""
  changes: [algo.lr_max]
init_from: policy:walk_thesis_pd  # walk_thesis_pd_symmetric_narrow's result, as the parent's
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  lr_max: 3.0e-4  # the adaptive rate never above its start: a fine-tune moves by small steps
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
