# @package _global_
# Diagnostic, not a deployable walk: walk_thesis_pd_direct_ground_steady_soft_capped_then_two_floors (half the resets nominal,
# half soft ground: 0.99 m/s on the nominal floor, fell 0/10; on soft ground 1.28 m/s, fell 3/10) with
# running past 1.1 m/s made to cost (overspeed, -8 per m/s over it), not just to pay nothing: every walk
# trained on a nominal floor as well ran a fifth faster on soft ground, past the cap, and fell there
# 3/10, and the one trained on soft ground alone paced itself at 1.12 m/s and did not. Does a charge
# for the excess make the walk pace itself on soft ground? This one is told the floor (the drawn
# friction and contact time in its observation, as ..._soft_capped_then_ground_oracle); ..._paced is blind.
# Evaluate it with its randomisation on and the draw pinned to the floor, e.g. soft ground:
#   bezlab-eval checkpoint=<run>/checkpoint.pt randomization.nominal_share=0
# (nominal: randomization.nominal_share=1).
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_soft_two_floors_paced_oracle
  parent: skills/walk_thesis_pd_direct_ground_steady_soft_capped_then_two_floors
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_soft_capped_then_two_floors' result (its critic included, its actor widened at zero weight): overspeed -8 past 1.1 m/s, and the drawn floor in the policy's observation (task.observations.physics: an oracle, not a deployable walk)"
  note: "2026-12-24 (fifteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 16.9 min with its evaluation beside one other training and, for a few minutes, the tests (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_steady_soft_capped_then_two_floors' seed-0 run (init_from=its checkpoint, the actor widened for the draw at zero weight). Seed 7, the draw pinned: nominal 0.933 m/s straight, 0.461 toward random goals, fell 0/10 and 0/10, walking on 0.931, fell 1/10; soft (2.5x) 0.936 / 0.450, fell 2/10 and 0/10, walking on 1.062, fell 2/10; slippery (0.5x, outside its two floors) 0.943 / 0.427, fell 0 and 0. Leg |da| 0.43, 10.8 % saturated, 12.4 touchdowns a second. Told the floor, it paced itself on soft ground too (0.94 m/s there), but slower on the nominal floor than its blind sibling and with two soft-ground falls: knowing the floor bought nothing over the charge alone"
  claim: ""
  changes: [task.rewards.overspeed, task.observations.physics]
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
  observations:
    physics: {}  # the oracle: the episode's drawn friction and softness, appended at zero weight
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
