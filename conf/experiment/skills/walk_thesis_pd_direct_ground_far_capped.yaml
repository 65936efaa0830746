# @package _global_
# Skill recipe: the fastest thesis-physics walk (walk_thesis_pd_direct_ground_far_steady, 1.18 m/s, falls 9/10
# on soft ground) fine-tuned with its velocity reward capped at 1.1 m/s instead of 1.5, so the speed it
# has past the target buys nothing and may be traded for footing.
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_far_capped
  parent: skills/walk_thesis_pd_direct_ground_far_steady
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_far_steady's result (its critic included): velocity reward capped at 1.1 m/s (was 1.5); algo.loc_bound null -> 5 (the default since 2026-12-24; its parent trained unbounded)"
  note: "2026-12-24 (fourteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 13.2 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_far_steady's seed-0 run (init_from=its checkpoint). Seed 7: 1.067 m/s straight, 0.382 toward random goals, fell 0/10 and 1/10, walking on 1.098, fell 0/10; seed 1000: 1.053 / 0.445, fell 1 and 0; leg |da| 0.33, 13.0 % saturated (parent 19 %); 11.1 touchdowns a second. Held out (seed 7, both inside the draws): low_friction 0.983 / 0.370 (92 % / 97 %), fell 1 and 1; soft_contacts 0.891 / 0.413 (84 % / 108 %), fell 4 and 1 (the parent 9 and 0), walking on 3/10 without a fall. The cap took 0.12 m/s and five soft-ground falls off the parent, over item 3's 1.0 still, but not enough footing, and the random goals stay under 0.55: not shipped; seed 2, 40 attempts: 1.053 / 0.460, fell 2/40 and 4/40; soft_contacts 0.915 / 0.432 (87 % / 94 %), fell 18/40 and 6/40 (16 and 2 extra: the 4/10 was no bad draw). Training seed 1 (from the seed-1 chain's _far_steady run, 0.886 m/s, which fell 7/10; 15.7 min with its evaluation beside one or two other jobs): seed 7 0.847 / 0.382, fell 0 and 0; seed 1000 0.843 / 0.385, fell 1 and 0; low_friction 0.773 / 0.322 (91 % / 84 %), fell 2 and 1; soft_contacts 0.876 / 0.309 (103 % / 81 %), fell 9 and 1: the cap took the nominal floor's falls away from that run (7/10 to 0/10) but not the soft ground's, and it stays under 1.0 m/s"
  claim: ""
  changes: [task.rewards.velocity_forward.max_speed, algo.loc_bound]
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
    distance: 8.0
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.1}  # speed past 1.1 m/s earns nothing: spend it on footing
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
