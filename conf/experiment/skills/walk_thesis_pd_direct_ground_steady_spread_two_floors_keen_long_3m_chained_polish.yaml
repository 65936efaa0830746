# @package _global_
# Skill recipe, one command from scratch: walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m_chained
# and 1 M frames more from its result with the learning rate annealed (14 M frames: seed 3's 13 M took
# 52.8 min alone, so about 57). physics=soft_contacts is one of its two training floors; low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m_chained_polish
  parent: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m_chained
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m_chained's result (its critic included): 1 M frames more with the learning rate's ceiling falling to lr_min (algo.lr_schedule linear)"
  note: "2026-12-25 (twenty-first session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 1.0 M frames from policy:walk_thesis_pd_two_floors (training seed 2's _3m_chained result, its critic included; `bezlab-train +experiment/skills=walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m_chained_polish seed=2 init_from=policy:walk_thesis_pd_two_floors sim.nthread=1 update_threads=1`), 10.1 min of training beside the CI suite and one other training. Its own evaluation, seed 1002 (nominal floor, the 2 m attempt): 0.935 m/s straight, 0.600 toward random goals, fell 0/10 and 0/10, walking on 1.190, fell 1/10; leg |da| 0.38, 6.9 % saturated. The same 1 M frames at the constant ceiling (algo.lr_schedule=constant, beside it): 0.959 / 0.603, fell 0 and 0, walking on 1.224, 2/10, 7.0 % saturated. Its start: 0.969 / 0.615, walking on 7/10 falls. One more million frames, annealed or not, keeps the 2 m attempt where it was (0.01-0.03 m/s slower) and steadies the walk past the goal (1-2 falls in 10 instead of 7); held-out floors and seed 7 not measured; not kept"
  claim: ""
  changes: [algo.lr_schedule, frames]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.5  # half the resets keep the nominal floor
  friction: {low: 1.0, high: 1.0}  # the nominal floor friction
  contact_time: {low: 2.5, high: 2.5}  # the other half: 50 ms contacts (physics=soft_contacts)
algo:
  symmetry_coef: 0.0  # no mirror loss, as the parent
  gamma: 0.98  # a shorter horizon, as walk_thesis_pd_symmetric_short
  lr_schedule: linear  # the ceiling falls from lr_max to lr_min by the last frame: the stage only polishes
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
