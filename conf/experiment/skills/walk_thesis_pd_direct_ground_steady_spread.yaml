# @package _global_
# Skill recipe: the shipped drawn-ground thesis walk (policy:walk_thesis_pd_ground, the _steady stage,
# 48.9 min from scratch here) taught in one 2 M-frame stage what five stages after it taught one at a
# time (..._soft_two_floors_paced_turning_near_spread_freer, 0.86 / 0.49 m/s over 2 m, walking on
# 0/10): random goals on 70 % of the episodes, straight goals drawn 2-8 m ahead, the speed paid up
# to 1.25 m/s and charged past it. The floor stays drawn as in the parent, so physics=low_friction
# and soft_contacts lie inside the draws: say so beside their numbers. One stage keeps the whole
# chain under item 3's 60 min. Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random
# goals, fell <= 2/10; held out >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread
  parent: skills/walk_thesis_pd_direct_ground_steady
  init_from_parent: false
  change: "from policy:walk_thesis_pd_ground (the parent's result, shipped with its critic): random goals on 70 % of the episodes, straight goals 2-8 m ahead, the speed paid up to 1.25 m/s and charged past it (overspeed -8)"
  note: "2026-12-25 (seventeenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 13.6 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time; 13.4 min of training), seed 0, from policy:walk_thesis_pd_ground (its critic included). Nominal floor, the 2 m attempt, seed 7: 0.863 m/s straight, 0.464 toward random goals, fell 0/10 and 0/10, walking on 1.072, fell 0/10; seed 1000: 0.844 / 0.471, fell 0 and 0, walking on 1.076, 1/10 (its parent, the shipped walk, on seed 7: 0.853 / 0.436; walking on, seed 2: 15/40). Held out (seed 7, both inside the draws): soft_contacts 0.873 / 0.472 (101 % / 102 %), fell 1 and 0, walking on 1.192 m/s, fell 10/10; low_friction 0.775 / 0.366 (90 % / 79 %), fell 0 and 1. Leg |da| 0.38, 11 % saturated, 11.4 touchdowns a second, 39 % on both feet. One stage bought what five did for the freer chain on the nominal floor (walking on 0-1/10, random goals +0.03), but slippery ground keeps 79 % toward random goals (under item 4's 80 %) and walking on soft ground falls 10/10; under item 3's 1.0 / 0.55: not kept. The chain from scratch: 48.9 min to the parent (alone on both cores) and this stage; alone on both cores a 2 M stage took 7.4 min (the parent's), so about 56 min"
  claim: ""
  changes: [init_from, task.params.fixed_share, task.params.distance_max, task.rewards.velocity_forward.max_speed, task.rewards.overspeed]
init_from: policy:walk_thesis_pd_ground  # walk_thesis_pd_direct_ground_steady's seed-0 result, shipped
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
    fixed_share: 0.3  # random goals on 70 % of the episodes
    distance_max: 8.0  # in training each straight goal 2-8 m ahead: walking on practised too
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.25}  # speed past 1.25 m/s earns nothing
    overspeed: {weight: -8.0, max_speed: 1.25}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
