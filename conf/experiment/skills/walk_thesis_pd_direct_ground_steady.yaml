# @package _global_
# Skill recipe: the drawn-ground thesis walk on the discount-0.98 stage (0.92 m/s, three straight falls
# on soft ground) with falls ten times as dear and the 2 m goal kept: walk_thesis_pd_direct_ground_far_steady's
# fall price without its far goal, which sped that walk to 1.18 m/s and felled it 9/10 on soft ground.
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady
  parent: skills/walk_thesis_pd_direct_ground_short
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_short's result (its critic included): fall -30 -> -300, 2 M frames; algo.loc_bound null -> 5 (the default since 2026-12-24; its parent trained unbounded)"
  note: "2026-12-24, AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 7.4 min with its evaluation, alone on both cores (sim.nthread=2 update_threads=2; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_short's seed-0 run (init_from=its checkpoint; trained unbounded, fine-tuned with algo.loc_bound=5, the default); the chain from scratch 10 M frames in four stages, 23.6 + 10.2 + 7.7 + 7.4 = 48.9 min here. Seed 7: 0.853 m/s straight, 0.436 toward random goals, fell 0/10 and 0/10, walking on 1.075, fell 3/10; seed 1000: 0.852 / 0.478, fell 0 and 0; leg |da| 0.38, 9 % saturated; 12.8 touchdowns a second, 33 % on both feet, 6.4 % in flight. Held out (seed 7, both inside the draws): low_friction 0.816 / 0.418 (96 % / 96 %), fell 0 and 0; soft_contacts 0.975 / 0.458 (114 % / 105 %), fell 1 and 0 (walking on 10/10): item 4's target met, 0.06 m/s slower than its parent (which fell 3/10 on soft ground) and 0.08 faster than the first stage; under item 3's 1.0 / 0.55. Shipped as policy:walk_thesis_pd_ground (2026-12-24). Training seed 1 (from the seed-1 chain's _short run, 6.8 min of training alone on both cores): seed 7 0.714 / 0.396, fell 0 and 0; seed 1000 0.713 / 0.406, fell 0 and 2; held out low_friction 0.694 / 0.384 (97 % / 97 %), fell 0 and 0; soft_contacts 0.787 / 0.318 (110 % / 80.3 %), fell 1 and 2: one random-goal fall over item 4's target, 0.14 m/s slower than seed 0; policy:walk_thesis_pd_ground on evaluation seed 2, 40 attempts (2026-12-24, fourteenth session, `bezlab-eval policy=walk_thesis_pd_ground episodes=40 seed=2 [physics=...]`): 0.857 / 0.537, fell 0/40 and 1/40; low_friction 0.807 / 0.476 (94 % / 89 %), fell 0 and 1; soft_contacts 0.971 / 0.503 (113 % / 94 %), fell 2 and 5 (2 and 4 extra in 40: item 4 holds on 40 attempts); walking on for the whole 10 s episode it falls 15/40 on the nominal floor, 14/40 slippery and 40/40 soft 2026-12-25 (twentieth session, AMD EPYC family 26 model 2, Zen 5), from the _short runs of training seeds 1 and 2 trained unbounded as that recipe pins (`bezlab-train +experiment/skills=walk_thesis_pd_direct_ground_steady seed=S init_from=<its checkpoint> sim.nthread=1 update_threads=1`, side by side): seed 1 (13.2 min) seed 1001 0.786 / 0.484 m/s, fell 0 and 0, 8.3 % saturated; seed 2 (12.9 min) seed 1002 0.835 / 0.525, fell 0 and 0, 3.5 % (the bounded chain: seed 0 0.830 / 0.451, seed 1 0.717 / 0.430); training seed 0 (alone on both cores but for the CI suite beside it, from the seed-0 _short run that stopped itself unbounded and went on with algo.loc_bound=5): seed 1000 0.884 / 0.504, fell 0 and 0, 22.3 % saturated 2026-12-25 (twenty-first session, AMD EPYC family 26 model 2, Zen 5), training seed 3 in the one command of walk_thesis_pd_direct_ground_steady_spread_two_floors_keen_long_3m_chained alone on both cores (default threads): 8.8 min, seed 1003 0.803 / 0.395, fell 0 and 1, 11.7 % saturated"
  claim: ""
  changes: [task.rewards.fall.weight, frames, algo.loc_bound]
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
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
