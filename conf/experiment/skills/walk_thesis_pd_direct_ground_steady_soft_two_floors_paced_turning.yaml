# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_soft_two_floors_paced (two floors, the speed past
# 1.1 m/s charged: nominal 0.958 / 0.490 m/s, fell 0 / 0; soft ground 0.983 / 0.384, fell 1 / 3) with
# random goals on 70 % of the episodes: its soft-ground falls and lost speed are toward random goals
# (turning on 50 ms ground), and toward them it makes under 0.55 m/s on the nominal floor too.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_turning
  parent: skills/walk_thesis_pd_direct_ground_steady_soft_two_floors_paced
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_soft_two_floors_paced' result (its critic included): random goals on 70 % of the episodes (fixed_share 0.5 -> 0.3)"
  note: "2026-12-25 (sixteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 15.5 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_steady_soft_two_floors_paced' seed-0 run (init_from=its checkpoint). Nominal floor, seed 7: 1.022 m/s straight, 0.428 toward random goals, fell 0/10 and 1/10, walking on 1.042, fell 0/10; seed 1000: 1.024 / 0.475, fell 1 and 0, walking on 1.046, 0/10. Soft ground (its other floor): 1.082 / 0.489 (106 % / 114 %), fell 1/10 and 0/10, walking on 1.118, fell 1/10; low_friction (outside the draws) 1.037 / 0.425 (101 % / 99 %), fell 2 and 1, walking on 2/10. Leg |da| 0.43, 17.5 % saturated. Straight over 1.0 m/s on both seeds with soft ground held (one extra fall) for the first time in thesis physics; slippery ground one fall over the target and random goals under 0.55 (0.43 / 0.48): not kept. Training seed 1 (seed=1, from the sixteenth session's seed-1 checkpoint of the chain, lost with its machine; 12.7 min beside one training), its own evaluation on seed 1001: 0.914 m/s straight (8 m), 0.533 toward random goals, fell 1/10 and 0/10, walking on 0.934, fell 0/10; its seed 7 and held-out floors were not measured (the machine was shut down first): 0.11 m/s slower straight than seed 0, 0.06 faster toward random goals"
  claim: ""
  changes: [task.params.fixed_share]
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
    distance: 8.0  # the straight goal 8 m ahead, as walk_thesis_pd_direct_ground_far_steady
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.1}  # speed past 1.1 m/s earns nothing: spend it on footing
    overspeed: {weight: -8.0, max_speed: 1.1}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
