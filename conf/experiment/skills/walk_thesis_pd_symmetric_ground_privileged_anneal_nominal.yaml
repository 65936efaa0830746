# @package _global_
# Skill recipe: walk_thesis_pd_symmetric_ground_privileged_slow (policy:walk_thesis_pd on
# randomised ground, the draws in its widened critic, lr_max 3e-4: soft_contacts fell it 5/10
# straight) with the changes that took the default-servo kick's nominal falls away
# (skills/kick_from_thesis_pd_tired_worn_ground_privileged_anneal_nominal): the ceiling annealed to
# lr_min, a quarter of the resets on the nominal physics; a fall twice as dear (-60: -120 cost a
# fifth of the speed in walk_thesis_pd_symmetric_ground_careful), and 2.5 M frames.
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): held out >= 80 % of every speed and at most one extra fall in 10, the
# training-physics walk >= 1.0 / 0.55 m/s.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_ground_privileged_anneal_nominal
  parent: skills/walk_thesis_pd_symmetric_ground_privileged_slow
  init_from_parent: false
  change: "walk_thesis_pd_symmetric_ground_privileged_slow with the ceiling annealed (algo.lr_schedule linear), a quarter of the resets on the nominal physics (randomization.nominal_share 0.25), fall -30 -> -60, 2.5 M frames"
  note: "2026-12-24, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 2.5 M frames, 33.5 min with its evaluation beside one training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from policy:walk_thesis_pd, its critic widened for the draws; evaluated without its randomisation. Seed 7: 0.983 m/s straight, 0.504 toward random goals, fell 0/10 and 1/10; seed 1000: 0.990 / 0.598, fell 0 and 0; walking on 1.20 m/s, fell 10/10; leg |da| 0.35, 2.6 % saturated. Held out (seed 7, both inside its draws): low_friction 0.952 / 0.456 (97 % / 90 %), fell 2 and 2; soft_contacts 1.070 / 0.386 (109 % / 77 %), fell 5/10 and 3/10 (policy:walk_thesis_pd: 10 and 4; _privileged_slow: 5 and 2). Soft ground's straight falls as _privileged_slow's, slippery ground one fall worse, the walk under 1.0 m/s: not kept"
  claim: ""
  changes: [algo.lr_schedule, randomization.nominal_share, task.rewards.fall.weight, frames]
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
init_from: policy:walk_thesis_pd  # walk_thesis_pd_symmetric_narrow's result, as the parent's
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
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -60.0}
  terminations:
    goal_reached: {time_out: true}
