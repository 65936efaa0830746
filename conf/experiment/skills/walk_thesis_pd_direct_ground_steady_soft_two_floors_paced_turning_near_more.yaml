# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning_near (the two-floor paced
# walk trained toward the thesis's 2 m goal: on seed 1000 0.855 m/s over the 2 m attempt, 0.498 toward
# random goals, fell 0 / 0, walking on 1.074; its parent made 0.80 m/s over 2 m on seed 7) trained 2 M
# frames more on the same recipe: is its start still getting faster?
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning_near_more
  parent: skills/walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning_near
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning_near' result (its critic included): 2 M frames more, the recipe unchanged"
  note: "2026-12-25 (sixteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 11.6 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning_near's seed-0 run (init_from=its checkpoint). Seed 1000 (the run's own evaluation, the 2 m attempt): 0.847 m/s straight, 0.481 toward random goals, fell 0/10 and 0/10, walking on 1.097, fell 6/10 (its parent there 0.855 / 0.498, walking on 2/10). Leg |da| 0.49, 11.5 % saturated. The start got no faster and walking on fell more (it is never trained past about 2.5 m): not evaluated further, not kept"
  claim: ""
  changes: []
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
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.1}  # speed past 1.1 m/s earns nothing: spend it on footing
    overspeed: {weight: -8.0, max_speed: 1.1}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
