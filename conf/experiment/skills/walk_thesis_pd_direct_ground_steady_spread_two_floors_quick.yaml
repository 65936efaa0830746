# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_spread_two_floors (one stage from policy:walk_thesis_pd_ground;
# seed 7 over 2 m 0.850 / 0.493 m/s, fell 0 / 0, walking on 0/10; both held-out floors held) with
# the speed toward the goal paid twice in the first second of each episode (start_speed,
# weight 4): the sure-footed walks lose their 1.0 m/s over 2 m, and their random goals, at the start
# from standstill. physics=soft_contacts is one of its two training floors; low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_quick
  parent: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors
  init_from_parent: false
  change: "walk_thesis_pd_direct_ground_steady_spread_two_floors with the speed toward the goal paid twice in the first second (start_speed weight 4, capped at 1.25 m/s)"
  note: "2026-12-25 (seventeenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 16.8 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time; 16.4 min of training, a few of them beside the tests too), seed 0, from policy:walk_thesis_pd_ground (its critic included). Its own evaluation, nominal floor, the 2 m attempt, seed 1000: 0.805 m/s straight, 0.482 toward random goals, fell 0/10 and 0/10, walking on 0.963, fell 0/10; leg |da| 0.38, 10.5 % saturated (without start_speed, _two_floors: 0.841 / 0.466, walking on 1.078). Speed toward a goal 100 m ahead, mean of 10 robots per quarter second from standstill (seed 7; experiments/results/start_profile.py): 0.25 0.61 0.76 0.86 0.93 0.95 0.97 ... 1.01 m/s, against _two_floors' 0.24 0.52 0.73 0.87 0.95 1.02 1.08 ... 1.13: the first half second a little faster, every later one slower. A bonus the policy and its critic cannot see the end of (neither observes the episode's time) bought no start and cost the cruise: slower than its parent; held-out floors not measured; not kept"
  claim: ""
  changes: [task.rewards.start_speed]
init_from: policy:walk_thesis_pd_ground  # as the parent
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
    distance_max: 8.0  # in training each straight goal 2-8 m ahead: walking on practised too
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.25}  # speed past 1.25 m/s earns nothing
    overspeed: {weight: -8.0, max_speed: 1.25}  # past the cap the walk pays twice what the velocity term paid for it
    start_speed: {weight: 4, seconds: 1.0, max_speed: 1.25}  # the first second's speed paid twice
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
