# @package _global_
# Skill recipe: walk_thesis_pd_symmetric_ground_privileged_anneal_nominal_gradual (soft_contacts
# still fell it 6/10) with the servos' recent position errors in the policy's
# observation (servo_error_history, 4 control steps = 67 ms at 60 Hz): on a soft floor the feet
# sink and the servos lag, which the robot can measure; the oracle twin (the drawn floor itself
# observed) halved the kick's soft-ground falls. The actor widened at zero weight for the term.
# physics=low_friction and soft_contacts lie inside the final draws: say so beside their numbers.
# Target (issue 12): held out >= 80 % of every speed and at most one extra fall in 10, the
# training-physics walk >= 1.0 / 0.55 m/s.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_ground_privileged_anneal_nominal_gradual_history
  parent: skills/walk_thesis_pd_symmetric_ground_privileged_anneal_nominal_gradual
  init_from_parent: false
  change: "walk_thesis_pd_symmetric_ground_privileged_anneal_nominal_gradual with the servo error history observed (4 steps, scale 0.05 rad)"
  note: "2026-12-24, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 2.5 M frames, 33.2 min with its evaluation beside one training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from policy:walk_thesis_pd, its actor widened for the history at zero weight, its critic for the draws; evaluated without its randomisation. Seed 7: 0.980 m/s straight, 0.542 toward random goals, fell 0/10 and 1/10; seed 1000: 0.975 / 0.599, fell 0 and 0; walking on 1.22 m/s, fell 10/10; leg |da| 0.34, 2.6 % saturated. Held out (seed 7, both inside the final draws): low_friction 0.948 / 0.478 (97 % / 88 %), fell 0 and 2; soft_contacts 1.055 / 0.380 (108 % / 70 %), fell 7/10 and 4/10. The training episodes fell 10-27 % of the time (_gradual: 5-28 %): the servos' lag did not tell the walk the floor is soft, it walks as fast there and falls as often; not kept"
  claim: ""
  changes: [task.observations.servo_error_history]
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
  observations:
    servo_error_history: {steps: 4, scale: 0.05}  # the servos' lag, newest first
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
