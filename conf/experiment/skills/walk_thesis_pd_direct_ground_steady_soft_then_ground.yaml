# @package _global_
# Skill recipe: walk_thesis_pd_direct_ground_steady_soft_only (trained on soft ground alone; on the
# nominal floor 0.996 m/s, fell 0/10, slippery 95 %, 0/10; on soft ground 1.21 m/s, fell 3/10) back on
# the drawn ground of its grandparent (friction 0.45-1.1x, contact time 0.8-3x, a quarter nominal)
# with its velocity reward capped at 1.1 m/s, so the extra speed soft ground gives it buys nothing.
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_soft_then_ground
  parent: skills/walk_thesis_pd_direct_ground_steady_soft_only
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_soft_only's result (its critic included), on the drawn ground again (randomization=ground, a quarter nominal): velocity reward capped at 1.1 m/s (was 1.5)"
  note: "2026-12-24 (fifteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 14.8 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_steady_soft_only's seed-0 run (init_from=its checkpoint). Seed 7: 0.947 m/s straight, 0.412 toward random goals, fell 0/10 and 0/10, walking on 0.959, fell 0/10; seed 1000: 0.947 / 0.451, fell 0 and 0, walking on 0/10. Held out (seed 7, both inside the draws): low_friction 0.978 / 0.411 (103 % / 100 %), fell 0 and 0; soft_contacts 1.132 / 0.417 (120 % / 101 %), fell 3/10 and 0/10, walking on 6/10. Leg |da| 0.41, 13.2 % saturated, 12.5 touchdowns a second, 10 % in flight (16 % on soft ground). Back on the mixed floor the cap slowed the nominal walk (0.996 to 0.947) and the soft ground's falls stayed (3/10): under 1.0 m/s and item 4 not held; not kept"
  claim: ""
  changes: [randomization.nominal_share, randomization.friction, randomization.contact_time, task.rewards.velocity_forward.max_speed]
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
