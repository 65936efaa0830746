# @package _global_
# Skill recipe: walk_thesis_pd_symmetric_ground_privileged_anneal_nominal_gradual (soft_contacts
# still fell it 6/10 straight) paid for fewer, longer steps (feet_air_time: each landing pays
# its foot's air time minus 0.15 s). That walk steps 5.8 times a second with each foot, 23 % of
# the time on both feet; on the 2.5x soft floor (a 50 ms contact time constant against its
# ~90 ms stance) it is in flight 24 % of the time and 7/10 are down within 2 s. policy:walk_sturdy
# (default servos) steps 3.9 times a second, 39 % on both feet, no flight, and stands 10/10 there.
# physics=low_friction and soft_contacts lie inside the final draws: say so beside their numbers.
# Target (issue 12): held out >= 80 % of every speed and at most one extra fall in 10, the
# training-physics walk >= 1.0 / 0.55 m/s.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_ground_privileged_anneal_nominal_gradual_cadence
  parent: skills/walk_thesis_pd_symmetric_ground_privileged_anneal_nominal_gradual
  init_from_parent: false
  change: "walk_thesis_pd_symmetric_ground_privileged_anneal_nominal_gradual with fewer, longer steps paid (feet_air_time weight 30, threshold 0.15 s)"
  note: "2026-12-24, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 2.5 M frames, 34.8 min with its evaluation beside one training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from policy:walk_thesis_pd, its critic widened for the draws; evaluated without its randomisation. Seed 7: 0.988 m/s straight, 0.530 toward random goals, fell 1/10 and 0/10; seed 1000: 1.004 / 0.575, fell 0 and 0; leg |da| 0.33-0.34, 3.3-3.6 % saturated; 11.2 touchdowns a second, 28 % of the steps on both feet, 3.7 % in flight (policy:walk_thesis_pd: 11.0, 23 %, 3.4 %). Held out (seed 7, both inside the final draws): low_friction 0.950 / 0.470 (96 % / 89 %), fell 0 and 1; soft_contacts 0.988 / 0.323 (100 % / 61 %), fell 8/10 and 4/10, 9.7 touchdowns a second, 9.2 % in flight. The air-time term's episode sum stayed at -35 to -44 (-40 at the start): 2.5 M frames of fine-tuning did not change the cadence, and soft ground fells it as before; not kept"
  claim: ""
  changes: [task.rewards.feet_air_time]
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
    feet_air_time: {weight: 30.0, threshold: 0.15}  # a landing costs 4.5 less its air time x 30: cadence
  terminations:
    goal_reached: {time_out: true}
