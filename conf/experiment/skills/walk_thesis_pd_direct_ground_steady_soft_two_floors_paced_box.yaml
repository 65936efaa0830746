# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_soft_two_floors_paced (two floors, the speed past
# 1.1 m/s charged: soft ground 0.983 m/s straight, fell 1/10; low_friction, never trained on, 0.989,
# fell 0/10 but 2/10 toward random goals) on a box of floors spanning both held-out ones: friction
# 0.5-1.0 of nominal and contact time 1-2.5x, a third of the resets nominal, still charged past 1.1 m/s
# (..._paced_ground took the whole drawn ground at 1.15 m/s and fell on both held-out floors).
# physics=low_friction and soft_contacts are corners of its draws.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_box
  parent: skills/walk_thesis_pd_direct_ground_steady_soft_two_floors_paced
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_soft_two_floors_paced' result (its critic included): floors drawn from friction 0.5-1.0 and contact time 1-2.5x, a third of the resets nominal"
  note: "2026-12-25 (sixteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 15.5 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_steady_soft_two_floors_paced' seed-0 run (init_from=its checkpoint). Nominal floor, seed 7: 0.996 m/s straight, 0.448 toward random goals, fell 1/10 and 0/10, walking on 1.012, fell 1/10; seed 1000: 1.006 / 0.482, fell 1 and 0, walking on 1/10. Both held-out floors are corners of its draws: soft_contacts 0.998 / 0.364 (100 % / 81 %), fell 2 and 4, walking on 5/10; low_friction 0.963 / 0.366 (97 % / 82 %), fell 1 and 2. Leg |da| 0.43, 17.0 % saturated. Drawing the floors between the two held-out ones brought back the soft-ground falls toward random goals (4/10): not kept"
  claim: ""
  changes: [randomization.nominal_share, randomization.friction.low, randomization.contact_time.low]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.34  # a third of the resets keep the nominal floor
  friction: {low: 0.5, high: 1.0}  # down to physics=low_friction's floor
  contact_time: {low: 1.0, high: 2.5}  # up to 50 ms contacts (physics=soft_contacts)
algo:
  symmetry_coef: 0.0  # no mirror loss, as the parent
  gamma: 0.98  # a shorter horizon, as walk_thesis_pd_symmetric_short
frames: 2_000_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness, for the critic only
  params:
    goal_mode: mixed
    fixed_share: 0.5
    distance: 8.0  # the straight goal 8 m ahead, as walk_thesis_pd_direct_ground_far_steady
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.1}  # speed past 1.1 m/s earns nothing: spend it on footing
    overspeed: {weight: -8.0, max_speed: 1.1}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
