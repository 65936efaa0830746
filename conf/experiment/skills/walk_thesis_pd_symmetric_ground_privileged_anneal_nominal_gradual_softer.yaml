# @package _global_
# Skill recipe: walk_thesis_pd_symmetric_ground_privileged_anneal_nominal_gradual (soft_contacts
# still fell it 6/10 straight) with the floor's contact time drawn up to 4x instead of 3x: the
# held-out soft floor (2.5x) was near the draw's edge, a sixth of the episodes as soft as it;
# now it lies inside, and a third of the drawn episodes are at least as soft.
# physics=low_friction and soft_contacts lie inside the final draws: say so beside their numbers.
# Target (issue 12): held out >= 80 % of every speed and at most one extra fall in 10, the
# training-physics walk >= 1.0 / 0.55 m/s.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_ground_privileged_anneal_nominal_gradual_softer
  parent: skills/walk_thesis_pd_symmetric_ground_privileged_anneal_nominal_gradual
  init_from_parent: false
  change: "walk_thesis_pd_symmetric_ground_privileged_anneal_nominal_gradual with the contact time drawn up to 4x (the schedule's end 3 -> 4)"
  note: "2026-12-24, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 2.5 M frames, 31.6 min with its evaluation beside one training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from policy:walk_thesis_pd, its critic widened for the draws; evaluated without its randomisation. Seed 7: 0.990 m/s straight, 0.483 toward random goals, fell 0/10 and 1/10; seed 1000: 1.000 / 0.583, fell 0 and 0; walking on 1.17 m/s, fell 10/10; leg |da| 0.35-0.36, 2.8-3.0 % saturated. Held out (seed 7, both inside the final draws): low_friction 0.981 / 0.480 (99 % / 99 %), fell 0 and 0 (met); soft_contacts 1.032 / 0.440 (104 % / 91 %), fell 6/10 and 2/10 (not met, as _gradual). The training episodes fell 5 % of the time at first, 39 % at the end (_gradual: 28 %): more soft floors drawn, as many soft-ground falls; not kept"
  claim: ""
  changes: [curriculum.schedules, randomization.contact_time]
curriculum:
  schedules:  # the ground's ranges widen from the nominal floor to the whole draw
    - {param: randomization.contact_time.high, start: 1.0, end: 4.0, frames: [0, 1_500_000]}
    - {param: randomization.friction.low, start: 1.0, end: 0.45, frames: [0, 1_500_000]}
randomization:
  contact_time: {dist: uniform, low: 0.8, high: 4.0}  # ground's 0.8-3x, softer floors drawn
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
