# @package _global_
# Diagnostic, not a deployable walk: walk_thesis_pd_direct_ground_steady_soft_capped_then_ground with the
# episode's drawn ground (friction, contact time) in the policy's observation as well as the critic's,
# trained from the same parent. A blind walk goes about a fifth faster on soft ground than on the
# nominal floor; one that knows the floor can pace itself on each: does it then walk 1.0 m/s on the
# nominal floor and keep its feet on the soft one?
# Evaluate it with its randomisation on and the draw pinned to the profile, e.g. soft ground:
#   bezlab-eval checkpoint=<run>/checkpoint.pt randomization.nominal_share=0
#     randomization.contact_time.low=2.5 randomization.contact_time.high=2.5
#     randomization.friction.low=1 randomization.friction.high=1
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_soft_capped_then_ground_oracle
  parent: skills/walk_thesis_pd_direct_ground_steady_soft_only_capped
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_soft_only_capped's result (its critic included, its actor widened at zero weight), on the drawn ground again (a quarter nominal) with the draw in the policy's observation too (task.observations.physics: an oracle, not a deployable walk), as walk_thesis_pd_direct_ground_steady_soft_capped_then_ground but for that"
  note: "2026-12-24 (fifteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 15.8 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_steady_soft_only_capped's seed-0 run (init_from=its checkpoint, the actor widened for the draw at zero weight). Seed 7, the draw pinned: nominal 1.011 m/s straight, 0.478 toward random goals, fell 0/10 and 0/10, walking on 1.008, fell 1/10; slippery (0.5x friction) 1.026 / 0.429, fell 0 and 1; soft (2.5x contact time) 1.203 / 0.433, fell 3/10 and 1/10, walking on 5/10. Leg |da| 0.40, 16 % saturated, 11.8 touchdowns a second, 11 % in flight (17 % on soft ground). Knowing the floor, it walks 1.0 m/s on the nominal one, but 1.20 m/s on soft ground, past the 1.1 m/s that still pays, and falls there 3/10 as its blind sibling does: it does not pace itself on soft ground even when it is told, so the falls come from what the training pays for, not from what the walk can sense"
  claim: ""
  changes: [randomization.nominal_share, randomization.friction, randomization.contact_time, task.observations.physics]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
algo:
  symmetry_coef: 0.0  # no mirror loss, as the parent
  gamma: 0.98  # a shorter horizon, as walk_thesis_pd_symmetric_short
frames: 2_000_000
task:
  observations:
    physics: {}  # the oracle: the episode's drawn friction and softness, appended at zero weight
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
