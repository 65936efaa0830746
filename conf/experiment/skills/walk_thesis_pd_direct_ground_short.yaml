# @package _global_
# Skill recipe: the next step of policy:walk_thesis_pd's chain (walk_thesis_pd_symmetric_short's change,
# the discount 0.99 -> 0.98) on a thesis walk learnt on the widening drawn ground, then sped up.
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_short
  parent: skills/walk_thesis_pd_direct_ground_fast
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_fast's result (its critic included): gamma 0.99 -> 0.98, 1.5 M frames"
  note: "2026-12-24, AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 1.5 M frames, 7.7 min with its evaluation beside one training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_fast's seed-0 run (init_from=its checkpoint). Seed 7: 0.916 m/s straight, 0.502 toward random goals, fell 0/10 and 0/10, walking on 1.084, fell 9/10; seed 1000: 0.907 / 0.503, fell 0 and 0; leg |da| 0.35, 12 % saturated; 11.3 touchdowns a second, 35 % on both feet, 10 % in flight. Held out (seed 7, both inside the draws): low_friction 0.828 / 0.451 (90 % / 90 %), fell 1 and 0; soft_contacts 0.954 / 0.476 (104 % / 95 %), fell 3 and 0: 0.10 m/s faster than its parent, but three straight falls on soft ground (the held-out target missed by two falls) Training seed 1 (the chain's seed-1 run, algo.loc_bound=5): seed 7 0.771 / 0.367, fell 0 and 1; seed 1000 0.760 / 0.448, fell 0 and 0; held out low_friction 0.686 / 0.372 (89 % / 101 %), fell 3 and 0; soft_contacts 0.805 / 0.393 (104 % / 107 %), fell 0 and 3: 0.15 m/s slower than seed 0's, and three extra falls 2026-12-25 (twentieth session, AMD EPYC family 26 model 2, Zen 5): the chain again unbounded as this recipe pins it (`-m +experiment/skills=walk_thesis_pd_direct_ground_short seed=S algo.loc_bound=null sim.nthread=1 update_threads=1`, seeds 1 and 2 side by side, one thread each): seed 1 (11.1 min) seed 1001 0.850 / 0.472, fell 0 and 2, 15.0 % saturated; seed 2 (11.2 min) seed 1002 0.847 / 0.567, fell 0 and 0, 5.2 % (bounded, seeds 0 and 1: 0.861 and 0.737) The one command of walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m_chained with seed 0 alone on both cores (default threads, twentieth session) stopped itself in this stage, unbounded: a non-finite gradient norm at iteration 186 (0.76 M of 1.5 M frames), the policy's pre-tanh mean at |loc| 39.5, its last good checkpoint kept; resumed with algo.loc_bound=5 (`bezlab-train resume=<its run> algo.loc_bound=5`, beside the CI suite) it went on: seed 1000 0.861 / 0.495 m/s, fell 0 and 0, 17.6 % saturated 2026-12-25 (twenty-first session, AMD EPYC family 26 model 2, Zen 5), training seed 3 in the one command of walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m_chained alone on both cores (default threads): 5.9 min, seed 1003 0.810 / 0.468, fell 0 and 0, 15.0 % saturated; unbounded, no blow-up"
  claim: ""
  changes: [algo.gamma, frames]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 0.0  # no mirror loss, as the parent
  gamma: 0.98  # a shorter horizon, as walk_thesis_pd_symmetric_short
frames: 1_500_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness, for the critic only
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
