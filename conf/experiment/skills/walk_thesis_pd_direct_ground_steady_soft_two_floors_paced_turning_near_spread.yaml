# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning_near (trained toward the
# thesis's 2 m goal: 0.861 m/s over 2 m, 0.497 toward random goals, both held-out floors held over 2 m;
# walking on it falls 3/10, 6/10 after 2 M frames more) with each straight goal drawn 2-8 m ahead:
# does walking on come back without losing the faster start? (..._turning_spread: the same from the 8 m walk.)
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning_near_spread
  parent: skills/walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning_near
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning_near's result (its critic included): the straight goals drawn 2-8 m ahead (distance_max 8)"
  note: "2026-12-25 (sixteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 11.5 min beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning_near's seed-0 run (init_from=its checkpoint); its own end-of-run evaluation stopped on a check of distance_max that refused the walking-on attempt's 100 m goal (mended the same day; the checkpoint, final at 2.0 M frames, was kept), so every figure is bezlab-eval's from main. Nominal floor, the 2 m attempt, seed 7: 0.764 m/s straight, 0.452 toward random goals, fell 0/10 and 0/10, walking on 0.980, fell 1/10; seed 1000: 0.783 / 0.431, fell 0 and 1, walking on 0.982, 1/10 (its parent on seed 7: 0.861 / 0.497, walking on 3/10). Soft ground (a training floor): 0.808 / 0.449 (106 % / 99 %), fell 0 and 0, walking on 1/10; low_friction (outside the draws) 0.777 / 0.442 (102 % / 98 %), fell 0 and 1, walking on 3/10. Leg |da| 0.44, 13.6 % saturated. Walking on came back (1/10) and both held-out floors hold, at the cost of the faster start (0.86 to 0.76 m/s over 2 m): not kept"
  claim: ""
  changes: [task.params.distance_max]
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
    velocity_forward: {weight: 4.0, max_speed: 1.1}  # speed past 1.1 m/s earns nothing: spend it on footing
    overspeed: {weight: -8.0, max_speed: 1.1}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
