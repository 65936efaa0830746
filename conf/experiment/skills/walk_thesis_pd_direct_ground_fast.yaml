# @package _global_
# Skill recipe: skills/walk_thesis_pd_direct_ground (the thesis walk learnt from scratch on the
# widening ground without the mirror-symmetry loss: 0.78 m/s straight, no straight fall on soft or
# slippery ground in 10) trained on with walk_thesis_pd_symmetric_fast's change, the one that sped
# up policy:walk_thesis_pd's chain: the forward-velocity reward doubled and half the goals random,
# the ground drawn over its whole range (the parent ended on it).
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_fast
  parent: skills/walk_thesis_pd_direct_ground
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground's result (its critic included): velocity_forward weight 2 -> 4, half random goals, the whole ground drawn from the start, 2 M frames"
  note: "2026-12-24, AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 10.2 min with its evaluation beside one or two trainings (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from the parent's seed-0 run (init_from=its checkpoint). Seed 7: 0.814 m/s straight, 0.444 toward random goals, fell 0/10 and 0/10, walking on 0.987, fell 0/10; seed 1000: 0.794 / 0.448, fell 0 and 0, walking on 2/10; leg |da| 0.34, 10 % saturated; 12.0 touchdowns a second, 35 % on both feet, 9.6 % in flight. Held out (seed 7, both inside the draws): low_friction 0.772 / 0.378 (95 % / 85 %), fell 0 and 0; soft_contacts 0.875 / 0.342 (107 % / 77 %), fell 0 and 2 (walking on 10/10). 0.04 m/s faster straight than its parent, two random-goal falls on soft ground that the parent did not have: the held-out target just missed, 81 % of the straight target Training seed 1 (its parent's seed-1 run; `-m +experiment/skills=walk_thesis_pd_direct_ground_far_steady seed=1`, with algo.loc_bound=5): seed 7 0.717 / 0.399, fell 0 and 0; seed 1000 0.716 / 0.408, fell 0 and 0; held out low_friction 0.659 / 0.353 (92 % / 88 %), fell 2 and 0; soft_contacts 0.743 / 0.425 (104 % / 107 %), fell 2 and 1: two extra falls on each, as seed 0 missed by one 2026-12-25 (twentieth session, AMD EPYC family 26 model 2, Zen 5): the chain again unbounded as this recipe pins it (`-m +experiment/skills=walk_thesis_pd_direct_ground_short seed=S algo.loc_bound=null sim.nthread=1 update_threads=1`, seeds 1 and 2 side by side, one thread each): seed 1 (13.7 min) seed 1001 0.813 / 0.453, fell 0 and 0, 10.3 % saturated; seed 2 (13.6 min) seed 1002 0.747 / 0.486, fell 0 and 0, 5.0 % (bounded, seeds 0 and 1: 0.713 and 0.693-0.716) 2026-12-25 (twenty-first session, AMD EPYC family 26 model 2, Zen 5), training seed 3 in the one command of walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m_chained alone on both cores (default threads): 7.5 min, seed 1003 0.617 / 0.347, fell 0 and 0, 9.3 % saturated (slower than its start, 0.657)"
  claim: ""
  changes: [curriculum.schedules, curriculum.stages, frames, task.params.goal_mode, task.rewards.velocity_forward.weight]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 0.0  # no mirror loss, as the parent
frames: 2_000_000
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
