# @package _global_
# Skill recipe: walk_thesis_pd_direct_ground_steady_soft_only_capped (trained on soft ground alone, capped at
# 1.1 m/s: there 1.12 m/s, fell 0/10; on the nominal floor 0.92 m/s, fell 0/10; slippery 6/10 falls)
# back on the drawn ground of its great-grandparent (friction 0.45-1.1x, contact time 0.8-3x, a quarter
# nominal), still capped: can a walk that holds both floors learn the slippery one and the nominal
# floor's speed without losing the soft one? walk_thesis_pd_direct_ground_steady_soft_capped_then_ground_oracle
# is the same with the draw in its observation.
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_soft_capped_then_ground
  parent: skills/walk_thesis_pd_direct_ground_steady_soft_only_capped
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_soft_only_capped's result (its critic included), on the drawn ground again (randomization=ground, a quarter nominal)"
  note: "2026-12-24 (fifteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 15.9 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_steady_soft_only_capped's seed-0 run (init_from=its checkpoint). Seed 7: 0.916 m/s straight, 0.421 toward random goals, fell 0/10 and 0/10, walking on 0.930, fell 0/10; seed 1000: 0.920 / 0.411, fell 0 and 0. Held out (seed 7, both inside the draws): low_friction 0.933 / 0.400 (102 % / 95 %), fell 0 and 0 (the parent 6/10); soft_contacts 1.007 / 0.385 (110 % / 91 %), fell 3/10 and 1/10, walking on 3/10 (the parent 0/10 at 1.12 m/s). Leg |da| 0.41, 16.5 % saturated, 12.6 touchdowns a second, 13 % in flight. It learnt the slippery floor and lost the soft one's footing in 2 M frames, and it is no faster on the nominal floor: not kept"
  claim: ""
  changes: [randomization.nominal_share, randomization.friction, randomization.contact_time]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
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
