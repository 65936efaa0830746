# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_soft_capped_then_two_floors (half the resets nominal,
# half soft ground: 0.99 m/s on the nominal floor, fell 0/10; on soft ground 1.28 m/s, fell 3/10) with
# running past 1.1 m/s made to cost (overspeed, -8 per m/s over it), not just to pay nothing: every walk
# trained on a nominal floor as well ran a fifth faster on soft ground, past the cap, and fell there
# 3/10, and the one trained on soft ground alone paced itself at 1.12 m/s and did not. Does a charge
# for the excess make the walk pace itself on soft ground, blind? (..._paced_oracle: knowing the floor.)
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_soft_two_floors_paced
  parent: skills/walk_thesis_pd_direct_ground_steady_soft_capped_then_two_floors
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_soft_capped_then_two_floors' result (its critic included): running past 1.1 m/s costs 8 per m/s (overspeed weight -8)"
  note: "2026-12-24 (fifteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 17.1 min with its evaluation beside one other training and, for a few minutes, the tests (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_steady_soft_capped_then_two_floors' seed-0 run (init_from=its checkpoint). Nominal floor, seed 7: 0.958 m/s straight, 0.490 toward random goals, fell 0/10 and 0/10, walking on 0.969, fell 0/10; seed 1000: 0.977 / 0.441, fell 1 and 1, walking on 1/10. Soft ground (its other floor): 0.983 / 0.384 (103 % / 78 %), fell 1/10 and 3/10, walking on 1.040, fell 1/10 (the parent there 1.276 m/s, fell 3/10, walking on 6/10); low_friction (outside the draws) 0.989 / 0.416 (103 % / 85 %), fell 0 and 2. Leg |da| 0.46, 12.1 % saturated, 14.5 touchdowns a second, 6 % in flight. The charge made the blind walk pace itself on soft ground (1.28 to 0.98 m/s there, straight falls 3 to 1, walking on 6 to 1): the straight attempts hold item 4 on both held-out floors; toward random goals soft ground keeps 78 % with three falls, and the nominal floor lost 0.03 m/s (under 1.0). Not kept"
  claim: ""
  changes: [task.rewards.overspeed]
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
    overspeed: {weight: -8.0, max_speed: 1.1}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
