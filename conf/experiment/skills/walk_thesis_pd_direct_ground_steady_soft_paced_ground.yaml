# @package _global_
# Skill recipe: walk_thesis_pd_direct_ground_steady_soft_two_floors_paced (two floors, the speed past 1.1 m/s
# charged: nominal 0.958 m/s, soft ground 0.983, fell 0/10 and 1/10 straight; toward random goals on
# soft ground 78 %, three falls; slippery, outside its floors, two random-goal falls) on the drawn
# ground (friction 0.45-1.1x, contact time 0.8-3x, a quarter nominal), the speed paid and free up to
# 1.15 m/s, so the nominal floor may get its last 0.04 m/s.
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_soft_paced_ground
  parent: skills/walk_thesis_pd_direct_ground_steady_soft_two_floors_paced
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_soft_two_floors_paced' result (its critic included), on the drawn ground (randomization=ground, a quarter nominal), speed paid and free up to 1.15 m/s (was 1.1)"
  note: "2026-12-24 (fifteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 14.5 min with its evaluation, alone (one thread, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_steady_soft_two_floors_paced's seed-0 run (init_from=its checkpoint). Seed 7: 0.971 m/s straight, 0.449 toward random goals, fell 0/10 and 1/10, walking on 0.997, fell 1/10; seed 1000: 0.964 / 0.436, fell 0 and 1. Held out (seed 7, both inside the draws): low_friction 1.006 / 0.428 (104 % / 95 %), fell 3/10 and 0/10; soft_contacts 1.010 / 0.451 (104 % / 100 %), fell 4/10 and 0/10, walking on 5/10. Leg |da| 0.43, 17 % saturated. Back on the drawn ground with the speed free up to 1.15 m/s, it gained 0.01 m/s on the nominal floor and lost its footing on both held-out floors (soft 1 to 4 falls, slippery 0 to 3) within 2 M frames: not kept"
  claim: ""
  changes: [randomization.nominal_share, randomization.friction, randomization.contact_time, task.rewards.velocity_forward.max_speed, task.rewards.overspeed.max_speed]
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
    velocity_forward: {weight: 4.0, max_speed: 1.15}  # speed past 1.15 m/s earns nothing
    overspeed: {weight: -8.0, max_speed: 1.15}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
