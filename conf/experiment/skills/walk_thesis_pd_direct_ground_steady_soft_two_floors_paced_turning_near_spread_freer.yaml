# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning_near_spread's change
# (straight goals drawn 2-8 m ahead: walking on back to 1/10, both held-out floors held, but 0.76 m/s
# over 2 m where its parent _near made 0.86) with the speed paid up to 1.25 m/s instead of 1.1 and
# charged past that: is it the pace held on the long walks that slowed the start?
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning_near_spread_freer
  parent: skills/walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning_near
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning_near's result (its critic included): straight goals drawn 2-8 m ahead, the speed paid up to 1.25 m/s and charged past it (max_speed 1.1 -> 1.25)"
  note: "2026-12-25 (sixteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 12.6 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning_near's seed-0 run (init_from=its checkpoint). Its own evaluation, nominal floor, the 2 m attempt, seed 1000: 0.864 m/s straight, 0.492 toward random goals, fell 0/10 and 0/10, walking on 1.085, fell 0/10; leg |da| 0.44, 15.7 % saturated, 13.7 touchdowns a second, 29 % on both feet, 5 % in flight (its parent _near on seed 1000: 0.855 / 0.498, walking on 2/10; _near_spread, capped at 1.1: 0.783 / 0.431, walking on 1/10). Paid up to 1.25 m/s, the spread goals kept _near's start and walked on without a fall. Seed 7 and the held-out floors were not measured: the machine was shut down during those evaluations and the checkpoint was lost with it (the seventeenth session trained the same goals in one stage from policy:walk_thesis_pd_ground instead: walk_thesis_pd_direct_ground_steady_spread). Under item 3's 1.0 / 0.55: not kept"
  claim: ""
  changes: [task.params.distance_max, task.rewards.velocity_forward.max_speed, task.rewards.overspeed.max_speed]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.5  # half the resets keep the nominal floor
  friction: {low: 1.0, high: 1.0}  # the nominal floor friction
  contact_time: {low: 2.5, high: 2.5}  # the other half: 50 ms contacts (physics=soft_contacts)
algo:
  symmetry_coef: 0.0  # no mirror loss, as the parent
  gamma: 0.98  # a shorter horizon, as walk_thesis_pd_symmetric_short
frames: 2_000_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness, for the critic only
  params:
    goal_mode: mixed
    fixed_share: 0.3  # random goals on 70 % of the episodes
    distance: 2.0  # the straight goal 2 m ahead, the thesis's goal
    distance_max: 8.0  # in training each straight goal 2-8 m ahead: walking on practised again
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.25}  # paid up to 1.25 m/s: the pace need not slow the start
    overspeed: {weight: -8.0, max_speed: 1.25}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
