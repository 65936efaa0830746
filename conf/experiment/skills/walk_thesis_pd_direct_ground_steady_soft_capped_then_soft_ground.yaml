# @package _global_
# Skill recipe: walk_thesis_pd_direct_ground_steady_soft_only_capped (trained on soft ground alone, capped at
# 1.1 m/s: there 1.12 m/s, fell 0/10; nominal floor 0.92, fell 0/10) on a softer drawn ground: friction
# 0.45-1.1x as before, contact time 2-3x (not 0.8-3x), a quarter of the resets nominal.
# Back on the drawn ground (..._soft_capped_then_ground, its blind sibling, and its oracle) both walks
# fell 3/10 on soft ground again, the oracle walking 1.20 m/s there past the 1.1 m/s cap: a 2.5x-or-softer
# floor is about a sixth of the ground recipe's resets, and a fall there costs less than the speed elsewhere.
# physics=low_friction (its friction, with nominal contacts) lies outside these draws, soft_contacts inside.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_soft_capped_then_soft_ground
  parent: skills/walk_thesis_pd_direct_ground_steady_soft_only_capped
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_soft_only_capped's result (its critic included), on a softer drawn ground: friction 0.45-1.1x, contact time 2-3x, a quarter nominal"
  note: "2026-12-24 (fifteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 15.5 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_steady_soft_only_capped's seed-0 run (init_from=its checkpoint). Seed 7: 0.981 m/s straight, 0.442 toward random goals, fell 0/10 and 0/10, walking on 0.990, fell 0/10; seed 1000: 0.986 / 0.448, fell 0 and 0. Held out: low_friction (outside the draws) 0.959 / 0.414 (98 % / 94 %), fell 0 and 0; soft_contacts (inside) 1.215 / 0.442 (124 % / 100 %), fell 3/10 and 0/10, walking on 6/10. Leg |da| 0.40, 11.6 % saturated, 12.0 touchdowns a second, 11 % in flight. Three resets in four on soft ground did not keep its footing there: it runs 1.22 m/s on soft ground, past the 1.1 m/s that pays, and falls 3/10 as the ground recipe's walks do; 0.02 m/s under 1.0 on the nominal floor. Not kept"
  claim: ""
  changes: [randomization.nominal_share, randomization.friction, randomization.contact_time]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
  contact_time: {low: 2.0, high: 3.0}  # soft ground only: 2-3x the nominal 20 ms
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
