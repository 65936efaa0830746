# @package _global_
# Diagnostic, not a deployable walk: walk_thesis_pd_direct_ground_steady_soft_only (trained on soft ground
# alone: there 1.21 m/s, fell 3/10; on the nominal floor 0.996 m/s, fell 0/10) with its velocity reward
# capped at 1.1 m/s, still on soft ground alone: does 50 ms ground carry the stiff drives at 1.1 m/s
# without a fall when the speed past it buys nothing? Read physics=soft_contacts as its training physics.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_soft_only_capped
  parent: skills/walk_thesis_pd_direct_ground_steady_soft_only
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_soft_only's result (its critic included), still on soft ground alone: velocity reward capped at 1.1 m/s (was 1.5)"
  note: "2026-12-24 (fifteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 14.2 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_steady_soft_only's seed-0 run (init_from=its checkpoint). On its training ground (physics=soft_contacts, seed 7): 1.124 m/s straight, 0.428 toward random goals, fell 0/10 and 1/10, walking on 1.157, fell 1/10 (the parent there 1.213 m/s, fell 3/10, walking on 5/10): 50 ms ground carries these stiff drives at 1.12 m/s with the feet under them, so item 4's soft ground is not out of reach for a walk over 1.0 m/s in itself. On the nominal floor, which it did not meet: seed 7 0.922 / 0.447, fell 0 and 1, walking on 0.930, fell 0/10; seed 1000 0.928 / 0.460, fell 0 and 0; low_friction 0.793 / 0.410, fell 6/10 and 0/10 (walking on 4/10). Leg |da| 0.41, 10.8 % saturated, 13.6 touchdowns a second, 7 % of the steps in flight (11 % on soft ground). The same gait goes a fifth faster on the soft floor than on the nominal one (1.12 against 0.92)"
  claim: ""
  changes: [task.rewards.velocity_forward.max_speed]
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
    velocity_forward: {weight: 4.0, max_speed: 1.1}  # speed past 1.1 m/s earns nothing: spend it on footing
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
