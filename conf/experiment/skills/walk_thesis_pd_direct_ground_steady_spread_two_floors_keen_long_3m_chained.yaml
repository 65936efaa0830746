# @package _global_
# Skill recipe, one command from scratch: walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m
# trained on its own chain instead of the shipped policy:walk_thesis_pd_ground, so that item 3's 60
# minutes are measured as a new user runs them: `bezlab-train -m
# +experiment/skills=walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m_chained` trains
# walk_thesis_pd_direct_ground, _fast, _short and _steady first (10 M frames), then this 3 M stage.
# physics=soft_contacts is one of its two training floors; low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m_chained
  parent: skills/walk_thesis_pd_direct_ground_steady
  init_from_parent: true
  change: "walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m from its parent chain's result (its critic included), not the shipped policy"
  note: "2026-12-25 (nineteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, seed 0, the one command alone on both cores (default threads; /usr/bin/time): 53.2 min of wall-clock for all five stages with their evaluations and recordings (training 17.6 + 7.8 + 6.3 + 8.4 + 12.4 = 52.6 min; 4.5 + 2.0 + 1.5 + 2.0 + 3.0 = 13.0 M frames): item 3's 60 min met as a new user runs it. Its _steady stage (seed 1000): 0.830 m/s straight, 0.451 toward random goals, fell 0 and 0 (policy:walk_thesis_pd_ground, the same recipes trained in 2026-12-24 without loc_bound in their first three stages: 0.852 / 0.478). This stage, the 2 m attempt: seed 7 0.864 / 0.483, fell 0/10 and 0/10, walking on 1.080, fell 7/10; seed 1000 0.873 / 0.509, fell 0 and 0, walking on 1.079, 3/10; leg |da| 0.30, 21.5 % saturated (over item 2's 14 %). Held out (seed 7): soft ground (a training floor) 0.922 / 0.385 (107 % / 79.7 %), fell 1 and 1, walking on 10/10; low_friction (outside the draws) 0.787 / 0.424 (91 % / 88 %), fell 0 and 0, walking on 4/10. From the shipped walk the same 3 M stage walked 0.95-1.00 / 0.51-0.59 over four training seeds: on its own chain, 0.13 m/s slower straight and 0.05-0.07 toward random goals; the chain's result, not the stage, sets how fast it ends: the 3 M stage again on this chain's _steady run with training seed 1 (`bezlab-train +experiment/skills=walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m seed=1 init_from=<that run>/checkpoint.pt`, 20.2 min beside one training, one thread each): seed 7 0.906 / 0.437, fell 0 and 0, walking on 1.099, 7/10; seed 1001 0.894 / 0.510, fell 0 and 0, walking on 1.124, 6/10; leg |da| 0.30, 17.5 % saturated; soft ground 0.950 / 0.451 (105 % / 103 %), fell 2 and 0 (two extra straight falls: over item 4); low_friction 0.799 / 0.411 (88 % / 94 %), fell 1 and 0. The one command with training seed 1 (seed=1 sim.nthread=1 update_threads=1 for the first three stages beside other jobs, then _steady and this stage with default threads from the _short run, init_from=<its checkpoint>): its stages on seed 1001 0.664 / 0.387, 0.693 / 0.428, 0.737 / 0.439 (fell 2), 0.717 / 0.430; this stage 0.745 / 0.426, fell 0 and 1, 28.8 % saturated (12.9 min of wall-clock alone); seed 7 0.756 / 0.416, fell 1 and 0, walking on 0.855, 2/10; soft ground 0.759 / 0.393 (100 % / 94 %), fell 1 and 1; low_friction 0.684 / 0.387 (90 % / 93 %), fell 0 and 0: item 4 held, 0.25 m/s under item 3's straight walk. Not kept The runs above trained every stage with algo.loc_bound=5 (the first three recipes then took the default). 2026-12-25 (twentieth session), the chain as the recipes now pin it (walk_thesis_pd_direct_ground, _fast and _short unbounded, as policy:walk_thesis_pd_ground's chain trained; _steady and this stage bounded), training seeds 1 and 2 side by side with one thread each (the first three stages as `-m +experiment/skills=walk_thesis_pd_direct_ground_short seed=S algo.loc_bound=null sim.nthread=1 update_threads=1`, then _steady and this stage by init_from, the same configuration as this one command; 87.8 and 86.4 min of wall-clock beside each other, /usr/bin/time). Its stages on the +1000 seed: seed 1 0.773, 0.813, 0.850, 0.786, this stage 0.875 / 0.516 m/s (bounded seed 1: 0.664, 0.693, 0.737, 0.717, 0.745 / 0.426); seed 2 0.746, 0.747, 0.847, 0.835, this stage 0.969 / 0.615. This stage, seed 7: training seed 1 0.869 / 0.487, fell 0/10 and 0/10, walking on 1.118, 2/10, leg |da| 0.37, 16.3 % saturated; soft ground 0.958 / 0.484 (110 % / 99 %), fell 0 and 0; low_friction 0.830 / 0.439 (96 % / 90 %), fell 0 and 1. Training seed 2 0.953 / 0.530, fell 0 and 0, walking on 1.324, 7/10, leg |da| 0.36, 7.0 % saturated (item 2's 14 % met); soft ground 1.062 / 0.522 (111 % / 98 %), fell 0 and 1; low_friction 0.923 / 0.479 (97 % / 90 %), fell 0 and 0. Unbounded first stages made the one command 0.13 m/s faster on training seed 1 and gave on training seed 2 the fastest thesis walk from scratch to hold both held-out floors: item 4 met by both seeds, random goals met on seed 1002 (0.615), 0.953-0.969 straight, 3-5 % under item 3's 1.0 Training seed 0's chain as the recipes pin it (twentieth session: its _short stopped itself unbounded at 0.76 M frames and was resumed with algo.loc_bound=5, what algo.loc_bound_fallback now does by itself), this stage from its _steady run (`bezlab-train +experiment/skills=walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m_chained seed=0 init_from=<that run>/checkpoint.pt`, default threads; killed at 0.16 M frames by the end of that session and resumed, 24.1 min of training beside other trainings, twenty-first session): seed 1000 0.912 / 0.543, fell 0 and 0, walking on 1.164, 6/10; seed 7 0.923 / 0.503, fell 0 and 0, walking on 1.196, 4/10; leg |da| 0.40, 25.3 % saturated (over item 2's 14 %); soft ground 0.995 / 0.471 (108 % / 94 %), fell 0 and 0; low_friction 0.864 / 0.458 (94 % / 91 %), fell 0 and 0. Item 4 held on a third training seed; over training seeds 0-2 on seed 7: 0.869-0.953 m/s straight, 0.487-0.530 toward random goals, no fall in 60 nominal attempts Training seed 3, this one command as a new user runs it, alone on both cores (`bezlab-train -m +experiment/skills=walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m_chained seed=3 hydra.sweep.dir=...`, default threads, twenty-first session; /usr/bin/time): 52.8 min of wall-clock for the five stages with their evaluations and recordings (training 16.9 + 7.5 + 5.9 + 8.8 + 13.1 = 52.2 min): item 3's 60 min met with the first three stages unbounded; no stage blew up. Its stages on seed 1003: 0.657 / 0.369, 0.617 / 0.347, 0.810 / 0.468, 0.803 / 0.395, this stage 0.893 / 0.469, fell 0 and 1, walking on 1.128, 1/10. This stage, seed 7: 0.902 / 0.450, fell 0 and 0, walking on 1.143, 1/10; leg |da| 0.42, 19.8 % saturated; soft ground 0.953 / 0.380 (106 % / 84 %), fell 0 and 3 (three extra toward random goals: over item 4); low_friction 0.821 / 0.386 (91 % / 86 %), fell 0 and 0. Over training seeds 0-3 on seed 7: 0.869-0.953 m/s straight, 0.450-0.530 toward random goals, no fall in 80 nominal attempts; item 4 held by three of the four"
  claim: ""
  changes: [randomization.nominal_share, randomization.friction, randomization.contact_time, task.params.fixed_share, task.params.distance_max, task.rewards.velocity_forward.weight, task.rewards.overspeed, frames]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.5  # half the resets keep the nominal floor
  friction: {low: 1.0, high: 1.0}  # the nominal floor friction
  contact_time: {low: 2.5, high: 2.5}  # the other half: 50 ms contacts (physics=soft_contacts)
algo:
  symmetry_coef: 0.0  # no mirror loss, as the parent
  gamma: 0.98  # a shorter horizon, as walk_thesis_pd_symmetric_short
frames: 3_000_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness, for the critic only
  params:
    goal_mode: mixed
    fixed_share: 0.3  # random goals on 70 % of the episodes
    distance_max: 12.0  # in training each straight goal 2-12 m ahead: the longest take the whole episode
  rewards:
    velocity_forward: {weight: 12.0, max_speed: 1.5}  # three times _two_floors' pay, up to 1.5 m/s
    overspeed: {weight: -24.0, max_speed: 1.5}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 17 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
