# @package _global_
# Diagnostic: policy:walk_thesis_pd (1.031 / 0.549 m/s, fell 0 / 0; on soft ground 1.045 m/s, fell
# 10/10) on two floors, half the resets nominal, half soft ground (2.5x contact time, physics=soft_contacts),
# paid for speed up to 1.1 m/s and charged past it (overspeed -8), falls -300: the change that made
# the drawn-ground walk pace itself on soft ground (walk_thesis_pd_direct_ground_steady_soft_two_floors_paced,
# 0.98 m/s there, 1/10), here on the faster walk that turns toward random goals at 0.55 m/s.
# physics=soft_contacts is one of its two training floors; low_friction lies outside.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_two_floors_paced
  parent: skills/walk_thesis_pd_symmetric_narrow
  init_from_parent: false
  change: "from policy:walk_thesis_pd (the parent's result, its critic widened for the floor): half the resets on soft ground (2.5x contact time), velocity paid up to 1.1 m/s and charged past it (overspeed -8), fall -300, 2 M frames; algo.loc_bound null -> 5 (the default since 2026-12-24; its parent trained unbounded)"
  note: "2026-12-25 (sixteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 16.4 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from policy:walk_thesis_pd, its critic widened for the floor. Nominal floor (the straight goal 2 m ahead), seed 7: 0.962 m/s straight, 0.547 toward random goals, fell 0/10 and 0/10, walking on 1.160, fell 4/10; seed 1000: 0.951 / 0.573, fell 0 and 0, walking on 1.153, fell 3/10. Soft ground (its other floor): 1.057 / 0.410 (110 % / 75 %), fell 6/10 and 2/10, walking on 10/10; low_friction (outside the draws) 0.875 / 0.473 (91 % / 86 %), fell 1 and 0, walking on 10/10. Leg |da| 0.34, 1.0 % saturated. Toward random goals it keeps policy:walk_thesis_pd's 0.55 m/s, but the charge that paced the drawn-ground walk did not find this gait a soft-ground footing in 2 M frames (6/10), and walking on it falls even on the nominal floor: not kept"
  claim: ""
  changes: [init_from, frames, randomization, task.critic_observations, task.rewards.velocity_forward.max_speed, task.rewards.overspeed.weight, task.rewards.fall.weight, algo.loc_bound]
randomization:
  nominal_share: 0.5  # half the resets keep the nominal floor
  friction: {low: 1.0, high: 1.0}  # the nominal floor friction
  contact_time: {low: 2.5, high: 2.5}  # 50 ms contacts (physics=soft_contacts)
init_from: policy:walk_thesis_pd  # walk_thesis_pd_symmetric_narrow's result, shipped
algo:
  symmetry_coef: 1.0
  gamma: 0.98
  init_from_std: 0.12
frames: 2_000_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness; the critic widened for them, at zero weight
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.1}  # speed past 1.1 m/s earns nothing: spend it on footing
    overspeed: {weight: -8.0, max_speed: 1.1}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 70 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
