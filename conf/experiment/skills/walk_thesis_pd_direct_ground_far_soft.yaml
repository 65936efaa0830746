# @package _global_
# Skill recipe: the fastest thesis-physics walk (walk_thesis_pd_direct_ground_far_steady, 1.18 m/s, falls 9/10
# on soft ground) fine-tuned on softer draws: contact time 1-3.5x nominal, nominal physics one reset in ten.
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_far_soft
  parent: skills/walk_thesis_pd_direct_ground_far_steady
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_far_steady's result (its critic included): contact time drawn 1-3.5x (was 0.8-3.0), nominal share 0.25 -> 0.1; algo.loc_bound null -> 5 (the default since 2026-12-24; its parent trained unbounded)"
  note: "2026-12-24 (fourteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 13.7 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_far_steady's seed-0 run (init_from=its checkpoint). Seed 7: 1.131 m/s straight, 0.425 toward random goals, fell 0/10 and 0/10, walking on 1.167, fell 0/10; seed 1000: 1.118 / 0.338, fell 0 and 1; leg |da| 0.40, 13.3 % saturated (parent 19 %); 12.4 touchdowns a second. Held out (seed 7, both inside the draws): low_friction 1.095 / 0.341 (97 % / 80 %), fell 2 and 1; soft_contacts 1.231 / 0.335 (109 % / 79 %), fell 6 and 3 (the parent 9 and 0), walking on 7/10. The softer draws took three soft-ground falls off the parent and kept its speed, but not the footing, and the random goals fell to 0.34-0.43: not shipped"
  claim: ""
  changes: [randomization.nominal_share, randomization.contact_time.low, randomization.contact_time.high, algo.loc_bound]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.1  # one reset in ten keeps the nominal physics, the rest draw
  contact_time: {dist: uniform, low: 1.0, high: 3.5}  # softer than the parent's 0.8-3.0: soft_contacts' 2.5x is no longer at the edge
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
    distance: 8.0
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
