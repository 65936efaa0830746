# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more (4 M frames,
# 0.987 / 0.525 m/s over 2 m on seed 7) 1 M frames more with the policy's std reset to 0.12 (it ends
# near 0.26), as walk_thesis_pd_symmetric_narrow took policy:walk_thesis_pd over 1.0 m/s: does a
# narrower search finish the walk's speed? physics=soft_contacts is one of its two training floors;
# low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more_narrow
  parent: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_more's result (its critic included): the policy's std reset to 0.12, 1 M frames"
  note: "2026-12-25 (eighteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, seed 0, one thread each beside one other training (sim.nthread=1 update_threads=1; /usr/bin/time). 1.0 M frames, 7.1 min with its evaluation, from _keen_long_more's seed-0 run (init_from=its checkpoint; 5 M frames from the shipped walk). Its first update reached KL 2.70 (a fresh Adam at std 0.12; 0.19 at the saved std), then 0.02-0.03. Nominal floor, the 2 m attempt, seed 1000: 0.956 m/s straight, 0.543 toward random goals, fell 0/10 and 0/10, walking on 1.227 m/s, fell 1/10; leg |da| 0.44, 11.2 % saturated (the parent on seed 1000: 0.997 / 0.530, walking on 3/10). A narrower search loses straight speed here rather than finishing it. Not kept"
  claim: ""
  changes: [algo.init_from_std, frames]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.5  # half the resets keep the nominal floor
  friction: {low: 1.0, high: 1.0}  # the nominal floor friction
  contact_time: {low: 2.5, high: 2.5}  # the other half: 50 ms contacts (physics=soft_contacts)
algo:
  symmetry_coef: 0.0  # no mirror loss, as the parent
  gamma: 0.98  # a shorter horizon, as walk_thesis_pd_symmetric_short
  init_from_std: 0.12  # a narrower search than the parent's ~0.26
frames: 1_000_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness, for the critic only
  params:
    goal_mode: mixed
    fixed_share: 0.3  # random goals on 70 % of the episodes
    distance_max: 12.0  # in training each straight goal 2-12 m ahead: the longest take the whole episode
  rewards:
    velocity_forward: {weight: 12.0, max_speed: 1.5}  # three times _two_floors' pay, up to 1.5 m/s
    overspeed: {weight: -24.0, max_speed: 1.5}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 17 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
