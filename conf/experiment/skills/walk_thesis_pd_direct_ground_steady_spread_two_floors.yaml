# @package _global_
# Diagnostic: walk_thesis_pd_direct_ground_steady_spread on the two floors of the chain it shortcuts
# (half the resets nominal, half soft ground at 2.5x contact time; no slippery draws): is it the
# floors, or the five stages, that made that chain sure-footed? physics=soft_contacts is one of its
# two training floors; low_friction lies outside them.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_spread_two_floors
  parent: skills/walk_thesis_pd_direct_ground_steady_spread
  init_from_parent: false
  change: "walk_thesis_pd_direct_ground_steady_spread on two floors: half the resets nominal, half soft ground (2.5x contact time, nominal friction)"
  note: "2026-12-25 (seventeenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 13.4 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time; 13.2 min of training), seed 0, from policy:walk_thesis_pd_ground (its critic included). Nominal floor, the 2 m attempt, seed 7: 0.850 m/s straight, 0.493 toward random goals, fell 0/10 and 0/10, walking on 1.079, fell 0/10; seed 1000: 0.841 / 0.466, fell 0 and 0, walking on 1.078, 0/10. Soft ground (a training floor): 0.943 / 0.448 (111 % / 91 %), fell 0 and 0, walking on 1.136 m/s, fell 8/10; low_friction (outside the draws) 0.792 / 0.438 (93 % / 89 %), fell 0 and 0, walking on 0/10. Leg |da| 0.40, 10 % saturated, 12.6 touchdowns a second, 30 % on both feet. Both held-out floors held on every 2 m and random-goal attempt, with no fall in 60, in one 2 M stage from the shipped walk (the freer chain took five stages to 0.86 / 0.49); walking on soft ground for the whole episode it still falls 8/10, and it is under item 3's 1.0 / 0.55: not kept. The chain from scratch: 48.9 min to the parent (alone on both cores) and this stage; alone on both cores a 2 M stage took 7.4 min (the parent's), so about 56 min"
  claim: ""
  changes: [randomization]
init_from: policy:walk_thesis_pd_ground  # as the parent
randomization:
  nominal_share: 0.5  # half the resets keep the nominal floor
  friction: {low: 1.0, high: 1.0}  # the nominal floor friction
  contact_time: {low: 2.5, high: 2.5}  # the other half: 50 ms contacts (physics=soft_contacts)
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
