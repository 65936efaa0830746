# @package _global_
# Skill recipe: walk_thesis_pd_symmetric_ground_privileged_anneal_nominal_gradual (soft_contacts
# still fell it 6/10 straight) charged for every control step with both feet off the floor
# (airborne, -4 a step, about the top velocity reward). policy:walk_thesis_pd is in flight 3.4 %
# of its steps on the nominal floor and 9 % on the 2.5x soft one, where it falls 10/10; paying for
# a longer stance (..._gradual_cadence) left its cadence as it was, so here the flight itself is
# what costs: a foot kept down while the other swings settles on a soft floor.
# physics=low_friction and soft_contacts lie inside the final draws: say so beside their numbers.
# Target (issue 12): held out >= 80 % of every speed and at most one extra fall in 10, the
# training-physics walk >= 1.0 / 0.55 m/s.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_ground_privileged_anneal_nominal_gradual_grounded
  parent: skills/walk_thesis_pd_symmetric_ground_privileged_anneal_nominal_gradual
  init_from_parent: false
  change: "walk_thesis_pd_symmetric_ground_privileged_anneal_nominal_gradual with the flight phases charged (airborne weight -4)"
  note: "2026-12-24, AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.5 M frames, 19.4 min with its evaluation beside one or two trainings and the test suite (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from policy:walk_thesis_pd, its critic widened for the draws; evaluated without its randomisation. Seed 7: 0.939 m/s straight, 0.529 toward random goals, fell 0/10 and 1/10; seed 1000: 0.938 / 0.547, fell 0 and 2; leg |da| 0.34, 1.7 % saturated; 11.3 touchdowns a second, 27 % of the steps on both feet, 1.8 % in flight (policy:walk_thesis_pd: 11.0, 23 %, 3.4 %). Held out (seed 7, both inside the final draws): low_friction 0.920 / 0.465 (98 % / 88 %), fell 0 and 1; soft_contacts 0.978 / 0.368 (104 % / 70 %), fell 8/10 and 4/10, in flight 8.1 % of its steps there. Half the flight on the nominal floor, the same on the soft one, 6 % of the straight speed lost: not kept"
  claim: ""
  changes: [task.rewards.airborne]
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
    airborne: {weight: -4.0}  # both feet off the floor, per control step
  terminations:
    goal_reached: {time_out: true}
