# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning (two floors, charged past
# 1.1 m/s, 70 % random goals: 1.022 m/s straight, 0.428 toward random goals on seed 7, fell 0 / 1; soft
# ground 106 % / 114 %, fell 1 / 0; low_friction 101 % / 99 %, fell 2 / 1) trained on
# 2 M frames more by small steps (the adaptive learning rate never above its start and falling to 1e-5
# by the last frame): does settling the same recipe take off the slippery-ground fall and the spread?
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning_annealed
  parent: skills/walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning' result (its critic included): the learning rate capped at its start and annealed to 1e-5"
  note: "2026-12-25 (sixteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 12.2 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning's seed-0 run (init_from=its checkpoint). Seed 1000 (the run's own evaluation; the straight goal 8 m ahead): 0.941 m/s straight, 0.474 toward random goals, fell 0/10 and 0/10, walking on 0.968, fell 0/10 (its parent there 1.024 / 0.475, fell 1 / 0, walking on 1.046). Leg |da| 0.40, 20.3 % saturated. By small steps the walk lost 0.08 m/s straight and gained nothing toward random goals; not evaluated further, not kept"
  claim: ""
  changes: [algo.lr_max, algo.lr_schedule]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.5  # half the resets keep the nominal floor
  friction: {low: 1.0, high: 1.0}  # the nominal floor friction
  contact_time: {low: 2.5, high: 2.5}  # the other half: 50 ms contacts (physics=soft_contacts)
algo:
  symmetry_coef: 0.0  # no mirror loss, as the parent
  gamma: 0.98  # a shorter horizon, as walk_thesis_pd_symmetric_short
  lr_max: 3.0e-4  # the adaptive rate never above its start: a fine-tune moves by small steps
  lr_schedule: linear  # that ceiling falls to lr_min (1e-5) by the last frame
frames: 2_000_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness, for the critic only
  params:
    goal_mode: mixed
    fixed_share: 0.3  # random goals on 70 % of the episodes
    distance: 8.0  # the straight goal 8 m ahead, as walk_thesis_pd_direct_ground_far_steady
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.1}  # speed past 1.1 m/s earns nothing: spend it on footing
    overspeed: {weight: -8.0, max_speed: 1.1}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
