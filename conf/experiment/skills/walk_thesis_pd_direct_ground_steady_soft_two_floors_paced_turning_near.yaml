# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning (two floors, charged past
# 1.1 m/s, 70 % random goals: 1.022 m/s straight, 0.428 toward random goals on seed 7, fell 0 / 1; soft
# ground 106 % / 114 %, fell 1 / 0; low_friction 101 % / 99 %, fell 2 / 1) with the straight goal
# 2 m ahead (the thesis's goal) instead of 8 m: the attempts toward random goals are a second or two
# from a standstill, and policy:walk_thesis_pd's lineage, trained on the 2 m goal, makes 0.55-0.57 m/s
# toward them where this one makes 0.43-0.48: does practice at starting buy random-goal speed?
# Its straight attempts are then measured at 2 m, as the thesis's and policy:walk_thesis_pd's.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning_near
  parent: skills/walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning' result (its critic included): the straight goal 2 m ahead (distance 8 -> 2)"
  note: "2026-12-25 (sixteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 12.3 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning's seed-0 run (init_from=its checkpoint). Nominal floor, the 2 m attempt, seed 7: 0.861 m/s straight, 0.497 toward random goals, fell 0/10 and 0/10, walking on 1.052, fell 3/10; seed 1000: 0.855 / 0.498, fell 0 and 0, walking on 1.074, fell 2/10 (its parent over the same 2 m on seed 7: 0.800 / 0.428, walking on 0/10). Soft ground (its other floor): 0.933 / 0.430 (108 % / 87 %), fell 0 and 1, walking on 1.298, fell 5/10; low_friction (outside the draws) 0.825 / 0.407 (96 % / 82 %), fell 0 and 1, walking on 8/10. Leg |da| 0.48, 12.2 % saturated. Practice at starting bought 0.06 m/s over 2 m and 0.02-0.07 toward random goals, and both held-out floors hold over the 2 m attempts; but walking on it falls again (3/10, 5/10 on soft ground, where it runs 1.30 m/s) and it is short of 1.0 / 0.55: not kept"
  claim: ""
  changes: [task.params.distance]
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
