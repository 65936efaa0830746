# @package _global_
# Diagnostic, not a deployable walk: the shipped walk_thesis_pd_ground (walk_thesis_pd_direct_ground_steady,
# 0.85 m/s; on soft ground 0.975 m/s, fell 1/10) fine-tuned on soft ground alone (every reset 2.5x
# contact time, physics=soft_contacts, nominal friction) toward the 8 m straight goal that sped the
# steady walk to 1.18 m/s (walk_thesis_pd_direct_ground_far_steady). With walk_thesis_pd_direct_ground_far_capped_soft_only
# from the fast side, it asks whether 50 ms ground carries these stiff drives at 1.0 m/s or more.
# Read physics=soft_contacts as its training physics.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_soft_only
  parent: skills/walk_thesis_pd_direct_ground_steady
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady's result (its critic included), on soft ground alone (contact time 2.5x, nominal friction at every reset), the straight goal 8 m ahead"
  note: "2026-12-24 (fifteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 15.1 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_steady's seed-0 run (init_from=its checkpoint; the shipped walk_thesis_pd_ground). On its training ground (physics=soft_contacts, seed 7): 1.213 m/s straight, 0.443 toward random goals, fell 3/10 and 0/10, walking on 1.272, fell 5/10: trained on nothing else and paid up to 1.5 m/s, it walks faster there than it keeps its feet. On the nominal floor, which it did not meet in these 2 M frames: seed 7 0.996 / 0.431, fell 0 and 0, walking on 0.995, fell 0/10; seed 1000 0.988 / 0.433, fell 0 and 0, walking on fell 1/10; low_friction 0.942 / 0.395 (95 % / 92 %), fell 0 and 0. Leg |da| 0.43, 14.0 % saturated, 13.2 touchdowns a second, 8 % of the steps in flight. The soft ground made the steady walk 0.14 m/s faster on the nominal floor (parent 0.853) and the long walk safe there (parent 3/10 falls walking on)"
  claim: ""
  changes: [randomization.nominal_share, randomization.friction, randomization.contact_time, task.params.distance]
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
    distance: 8.0  # the straight goal 8 m ahead, as walk_thesis_pd_direct_ground_far_steady
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
