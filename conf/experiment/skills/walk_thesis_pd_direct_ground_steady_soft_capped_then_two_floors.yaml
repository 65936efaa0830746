# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_soft_only_capped (trained on soft ground alone, capped at
# 1.1 m/s: there 1.12 m/s, fell 0/10; nominal floor 0.92, fell 0/10) on two floors, half the resets the
# nominal one, half soft ground (2.5x contact time, physics=soft_contacts) with the nominal friction.
# Back on the drawn ground (..._soft_capped_then_ground, its blind sibling, and its oracle) both walks
# fell 3/10 on soft ground again, the oracle walking 1.20 m/s there past the 1.1 m/s cap: a 2.5x-or-softer
# floor is about a sixth of the ground recipe's resets, and a fall there costs less than the speed elsewhere.
# physics=soft_contacts is one of its two training floors; low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_soft_capped_then_two_floors
  parent: skills/walk_thesis_pd_direct_ground_steady_soft_only_capped
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_soft_only_capped's result (its critic included), on two floors: half the resets nominal, half 2.5x contact time with the nominal friction"
  note: "2026-12-24 (fifteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 16.0 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_steady_soft_only_capped's seed-0 run (init_from=its checkpoint). Nominal floor, seed 7: 0.989 m/s straight, 0.448 toward random goals, fell 0/10 and 2/10, walking on 1.027, fell 0/10; seed 1000: 0.990 / 0.461, fell 0 and 1. Soft ground (physics=soft_contacts, its other floor): 1.276 / 0.477 (129 % / 106 %), fell 3/10 and 0/10, walking on 6/10; low_friction (outside) 1.006 / 0.447, fell 0 and 0. Leg |da| 0.43, 9.4 % saturated, 13.4 touchdowns a second, 5 % in flight (9 % on soft ground). Half its resets on soft ground, and it runs there 1.28 m/s and falls 3/10, as its parent did not at 1.12 (trained there alone): paid for speed on the nominal floor, the walk runs a fifth faster on the soft one, whatever the share"
  claim: ""
  changes: [randomization.nominal_share]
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
    fixed_share: 0.5
    distance: 8.0  # the straight goal 8 m ahead, as walk_thesis_pd_direct_ground_far_steady
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.1}  # speed past 1.1 m/s earns nothing: spend it on footing
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
