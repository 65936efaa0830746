# @package _global_
# Diagnostic, not a deployable walk: walk_thesis_pd_direct_ground_far_capped (1.07 m/s, soft ground 4/10
# falls, 18/40 on seed 2) fine-tuned on soft ground alone: every reset draws the contact time 2.5x
# (physics=soft_contacts, 50 ms) and the nominal friction. The question: can a thesis-physics walk
# hold 1.0 m/s on 50 ms ground at all when that is all it meets (then the gap is one policy for both
# floors), or does that ground cap the speed of these stiff drives (then item 4 is out of reach over
# about 0.9 m/s, and the closing note says so)? Read physics=soft_contacts as its training physics.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_far_capped_soft_only
  parent: skills/walk_thesis_pd_direct_ground_far_capped
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_far_capped's result (its critic included), on soft ground alone: contact time 2.5x (physics=soft_contacts) and nominal friction at every reset"
  note: "2026-12-24 (fifteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 15.1 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_far_capped's seed-0 run (init_from=its checkpoint). On its training ground (physics=soft_contacts, seed 7): 0.977 m/s straight, 0.330 toward random goals, fell 0/10 and 3/10, walking on 1.065, fell 0/10 (the parent there: 0.891 / 0.413, fell 4 and 1). On the nominal floor, which it did not meet in these 2 M frames: seed 7 0.942 / 0.365, fell 1 and 2, walking on 0.960, fell 1; seed 1000 0.931 / 0.386, fell 0 and 2; low_friction 0.831 / 0.312, fell 1 and 4. Leg |da| 0.36, 14.7 % saturated, 11.3 touchdowns a second, 11 % of the steps in flight. Trained on it alone, 50 ms ground carries this walk at 0.98 m/s with its feet under it straight; it loses 0.13 m/s on the nominal floor and its turns"
  claim: ""
  changes: [randomization.nominal_share, randomization.friction, randomization.contact_time]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.0  # every reset draws
  friction: {low: 1.0, high: 1.0}  # the nominal floor friction
  contact_time: {low: 2.5, high: 2.5}  # 50 ms contacts: physics=soft_contacts, pinned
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
    velocity_forward: {weight: 4.0, max_speed: 1.1}  # speed past 1.1 m/s earns nothing: spend it on footing
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
