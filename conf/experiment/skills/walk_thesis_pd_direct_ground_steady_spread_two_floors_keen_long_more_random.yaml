# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more (4 M frames,
# 0.987 / 0.525 m/s over 2 m on seed 7) 1 M frames more with random goals on 85 % of the episodes
# instead of 70 %: its random-goal walk is the further short of item 3 (0.025 m/s against 0.013
# straight). physics=soft_contacts is one of its two training floors; low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more_random
  parent: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more's result (its critic included): random goals on 85 % of the episodes (fixed_share 0.3 -> 0.15), 1 M frames"
  note: "2026-12-25 (eighteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, seed 0, one thread each beside one other training (sim.nthread=1 update_threads=1; /usr/bin/time). 1.0 M frames, 7.9 min with its evaluation, from _keen_long_more's seed-0 run (5 M frames from the shipped walk, about 67 min from scratch). Nominal floor, the 2 m attempt: seed 7 0.951 m/s straight, 0.548 toward random goals, fell 0/10 and 0/10, walking on 1.276, fell 5/10; seed 1000 0.985 / 0.574, fell 0 and 0, walking on 1.261, 7/10; leg |da| 0.45, 12.5 % saturated. Held out (seed 7): soft ground (a training floor) 1.037 / 0.546 (109 % / 100 %), fell 1 and 0, walking on 10/10; low_friction (outside the draws) 0.930 / 0.501 (98 % / 91 %), fell 0 and 0, walking on 9/10. More random goals trade straight speed for random-goal speed (parent on seed 7: 0.987 / 0.525): 0.002 m/s short toward random goals on seed 7, 0.049 straight. Not kept"
  claim: ""
  changes: [task.params.fixed_share, frames]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.5  # half the resets keep the nominal floor
  friction: {low: 1.0, high: 1.0}  # the nominal floor friction
  contact_time: {low: 2.5, high: 2.5}  # the other half: 50 ms contacts (physics=soft_contacts)
algo:
  symmetry_coef: 0.0  # no mirror loss, as the parent
  gamma: 0.98  # a shorter horizon, as walk_thesis_pd_symmetric_short
frames: 1_000_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness, for the critic only
  params:
    goal_mode: mixed
    fixed_share: 0.15  # random goals on 85 % of the episodes
    distance_max: 12.0  # in training each straight goal 2-12 m ahead: the longest take the whole episode
  rewards:
    velocity_forward: {weight: 12.0, max_speed: 1.5}  # three times _two_floors' pay, up to 1.5 m/s
    overspeed: {weight: -24.0, max_speed: 1.5}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 17 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
