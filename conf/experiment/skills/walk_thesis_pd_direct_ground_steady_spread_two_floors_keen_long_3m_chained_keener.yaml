# @package _global_
# Skill recipe, one command from scratch: walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m_chained
# with the speed toward the goal paid half as much again (velocity_forward 12 -> 18, overspeed -24 -> -36):
# its walk cruises at 1.39 m/s, under the 1.5 m/s cap, and covers 2 m in 2.05 s (item 3: 2.0).
# physics=soft_contacts is one of its two training floors; low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m_chained_keener
  parent: skills/walk_thesis_pd_direct_ground_steady
  init_from_parent: true
  change: "walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m_chained with velocity_forward 12 -> 18 and overspeed -24 -> -36"
  note: "2026-12-25 (twenty-first session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 3.0 M frames, training seed 2 from the _steady run of training seed 2's chain (the one that made policy:walk_thesis_pd_two_floors: `bezlab-train +experiment/skills=walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m_chained_keener seed=2 init_from=<that _steady run>/checkpoint.pt sim.nthread=1 update_threads=1`), side by side with the other variant and the first minutes of another training (26.2-26.5 min of training, /usr/bin/time). Its own evaluation, seed 1002 (nominal floor, the 2 m attempt): 0.907 m/s straight, 0.587 toward random goals, fell 0/10 and 1/10, walking on 1.215, fell 4/10; leg |da| 0.33, 5.5 % saturated. The same stage without the extra pay (policy:walk_thesis_pd_two_floors, the same start and seed): 0.969 / 0.615, fell 0 and 0: half as much again for speed walked 0.06 m/s slower straight and 0.03 toward random goals; held-out floors and seed 7 not measured; not kept"
  claim: ""
  changes: [randomization.nominal_share, randomization.friction, randomization.contact_time, task.params.fixed_share, task.params.distance_max, task.rewards.velocity_forward.weight, task.rewards.overspeed, frames]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.5  # half the resets keep the nominal floor
  friction: {low: 1.0, high: 1.0}  # the nominal floor friction
  contact_time: {low: 2.5, high: 2.5}  # the other half: 50 ms contacts (physics=soft_contacts)
algo:
  symmetry_coef: 0.0  # no mirror loss, as the parent
  gamma: 0.98  # a shorter horizon, as walk_thesis_pd_symmetric_short
frames: 3_000_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness, for the critic only
  params:
    goal_mode: mixed
    fixed_share: 0.3  # random goals on 70 % of the episodes
    distance_max: 12.0  # in training each straight goal 2-12 m ahead: the longest take the whole episode
  rewards:
    velocity_forward: {weight: 18.0, max_speed: 1.5}  # half as much again as _3m_chained, up to 1.5 m/s
    overspeed: {weight: -36.0, max_speed: 1.5}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 17 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
