# @package _global_
# Skill recipe: walk_thesis_pd_symmetric_ground_privileged_anneal_nominal (the thesis-physics walk
# fine-tuned on randomised ground from its first update: soft_contacts fell it 5/10 straight) with
# the ground's ranges widened gradually: the softest and the most slippery floor reach the draws
# over the first 1.5 M frames (curriculum.schedules on randomization.<entry>.<bound>), the last
# 1 M on the whole range.
# physics=low_friction and soft_contacts lie inside the final draws: say so beside their numbers.
# Target (issue 12): held out >= 80 % of every speed and at most one extra fall in 10, the
# training-physics walk >= 1.0 / 0.55 m/s.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_ground_privileged_anneal_nominal_gradual
  parent: skills/walk_thesis_pd_symmetric_ground_privileged_anneal_nominal
  init_from_parent: false
  change: "walk_thesis_pd_symmetric_ground_privileged_anneal_nominal with the ground's ranges widened over the first 1.5 M frames (curriculum.schedules: contact time's high end 1 -> 3x, friction's low end 1 -> 0.45x)"
  note: "2026-12-24, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 2.5 M frames, 30.9 min beside one training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from policy:walk_thesis_pd, its critic widened for the draws; evaluated without its randomisation (the run's own evaluation stopped on the schedule, mended in bezlab-eval the same day). Seed 7: 0.958 m/s straight, 0.548 toward random goals, fell 0/10 and 0/10; seed 1000: 0.946 / 0.586, fell 0 and 0; walking on 1.19 m/s, fell 10/10; leg |da| 0.35, 1.7 % saturated. Held out (seed 7, both inside the final draws): low_friction 0.928 / 0.509 (97 % / 93 %), fell 0 and 0 (met); soft_contacts 0.973 / 0.499 (102 % / 91 %), fell 6/10 and 1/10 (not met). The training episodes fell 5 % of the time on the narrow ranges at first, 19-28 % as they widened: slippery ground held, soft ground's straight falls as before, the walk 4 % under 1.0 m/s: not kept"
  claim: ""
  changes: [curriculum.schedules]
curriculum:
  schedules:  # the ground's ranges widen from the nominal floor to the whole draw
    - {param: randomization.contact_time.high, start: 1.0, end: 3.0, frames: [0, 1_500_000]}
    - {param: randomization.friction.low, start: 1.0, end: 0.45, frames: [0, 1_500_000]}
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
