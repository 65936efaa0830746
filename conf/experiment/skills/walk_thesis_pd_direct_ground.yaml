# @package _global_
# Skill recipe: skills/walk_thesis_pd_symmetric_scratch_ground (the thesis-physics walk learnt
# from scratch on the widening ground) without the mirror-symmetry loss, i.e. walk_thesis_pd_direct
# on that ground. With the loss it learnt to hop on both feet together (40 % of its steps in flight,
# 54 % on both feet); an in-phase gait meets the loss as well as an alternating one, and the loss
# shapes what the first frames of learning find. Without it, does the drawn ground still give a hop?
# physics=low_friction and soft_contacts lie inside the final draws: say so beside their numbers.
# Target (issue 12): held out >= 80 % of every speed and at most one extra fall in 10, the
# training-physics walk >= 1.0 / 0.55 m/s.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /curriculum: walk_mixed_goal
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground
  parent: skills/walk_thesis_pd_symmetric_scratch_ground
  init_from_parent: false
  change: "walk_thesis_pd_symmetric_scratch_ground without the mirror-symmetry loss (algo.symmetry_coef 1 -> 0)"
  note: "2026-12-24, AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 4.5 M frames, 23.6 min with its evaluation beside one or two trainings (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from scratch; evaluated without its randomisation. Seed 7: 0.777 m/s straight, 0.436 toward random goals, fell 0/10 and 0/10, walking on 0.981, fell 2/10; seed 1000: 0.782 / 0.452, fell 0 and 0, walking on 4/10; leg |da| 0.36, 5.9-6.3 % saturated; an alternating walk with flight: 13.0 touchdowns a second, 39 % of the steps on both feet, 11-12 % in flight. Held out (seed 7, both inside the final draws): low_friction 0.735 / 0.394 (95 % / 90 %), fell 0 and 0; soft_contacts 0.900 / 0.348 (116 % / 79.8 %), fell 0 and 1 (walking on for the episode 10/10): the held-out target met over the attempts but for 0.2 points toward random goals on soft ground, without the flight charge, so it is the gait being learnt on the drawn ground that holds the soft floor, not the absence of flight; the mirror loss had made it a hop. 78 % / 79 % of the speed targets; trained on in _fast Training seed 1 (2026-12-24, thirteenth session, the same machine, with algo.loc_bound=5, the default since; 29.5 min of training beside two or three other jobs): seed 7 0.679 / 0.337 m/s, fell 0 and 0; seed 1000 0.681 / 0.384, fell 0 and 0; held out low_friction 0.655 / 0.288 (96 % / 85 %), fell 1 and 1; soft_contacts 0.653 / 0.340 (96 % / 101 %), fell 1 and 1: item 4's target met on a second training seed, 0.10 m/s slower than seed 0 Training seed 2 (the same session and machine, algo.loc_bound=5; 26.4 min with its evaluation beside two or three other jobs): seed 7 0.731 / 0.383, fell 0 and 0; seed 1000 0.724 / 0.424, fell 0 and 0; held out low_friction 0.720 / 0.358 (98 % / 93 %), fell 0 and 0; soft_contacts 0.853 / 0.382 (117 % / 99.7 %), fell 0 and 1: item 4's target met on training seeds 1 and 2 (seed 0 0.2 points short), at 0.68-0.78 m/s 2026-12-25 (twentieth session, AMD EPYC family 26 model 2, Zen 5): the chain again unbounded as this recipe pins it (`-m +experiment/skills=walk_thesis_pd_direct_ground_short seed=S algo.loc_bound=null sim.nthread=1 update_threads=1`, seeds 1 and 2 side by side, one thread each): seed 1 (29.2 min of training) seed 1001 0.773 / 0.417 m/s, fell 0 and 1, 7.3 % saturated; seed 2 (29.1 min) seed 1002 0.746 / 0.442, fell 0 and 1, 4.1 %. Unbounded over training seeds 0-2: 0.75-0.78 m/s straight on the +1000 seed; bounded (seeds 0-2, algo.loc_bound=5): 0.64-0.72 2026-12-25 (twenty-first session, AMD EPYC family 26 model 2, Zen 5), training seed 3 in the one command of walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m_chained alone on both cores (default threads): 16.9 min of training, seed 1003 0.657 / 0.369 m/s, fell 0 and 0, 5.5 % saturated (unbounded over training seeds 0-3: 0.66-0.78 straight)"
  claim: ""
  changes: [algo.symmetry_coef]
curriculum:
  schedules:  # the ground's ranges widen from the nominal floor to the whole draw
    - {param: randomization.contact_time.high, start: 1.0, end: 3.0, frames: [1_000_000, 3_000_000]}
    - {param: randomization.friction.low, start: 1.0, end: 0.45, frames: [1_000_000, 3_000_000]}
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 0.0  # no mirror loss
frames: 4_500_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness, for the critic only
  rewards:
    velocity_forward: {max_speed: 1.5}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
