# @package _global_
# Diagnostic, not a deployable walk: policy:walk_thesis_pd (on soft ground 1.045 m/s, fell 10/10) trained
# on soft ground alone (2.5x contact time at every reset), paid up to 1.1 m/s and charged past it:
# does the fast walk find a soft-ground footing, as the drawn-ground walk did (..._steady_soft_only_capped:
# 1.12 m/s there, 0/10)? Read physics=soft_contacts as its training physics.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_soft_only_paced
  parent: skills/walk_thesis_pd_symmetric_narrow
  init_from_parent: false
  change: "from policy:walk_thesis_pd (the parent's result, its critic widened for the floor): soft ground alone (2.5x contact time), velocity paid up to 1.1 m/s and charged past it (overspeed -8), fall -300, 2 M frames; algo.loc_bound null -> 5 (the default since 2026-12-24; its parent trained unbounded)"
  note: "2026-12-25 (sixteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 16.7 min with its evaluation beside one other training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from policy:walk_thesis_pd, its critic widened for the floor. On soft ground (its training floor), seed 7: 1.066 m/s straight (2 m goal), 0.470 toward random goals, fell 4/10 and 1/10, walking on 1.151, fell 10/10. Nominal floor, seed 7: 0.936 / 0.486, fell 0 and 1, walking on 8/10; seed 1000: 0.939 / 0.509, fell 0 and 3, walking on 8/10; low_friction 0.885 / 0.446, fell 1 and 2. Leg |da| 0.35, 1.0 % saturated. Trained on soft ground alone policy:walk_thesis_pd's gait still falls there (the drawn-ground walk, trained so, walked it at 1.12 m/s with no fall): the fast thesis walk is the wrong start for soft ground; its two-floor sequel was stopped unrun. Not kept"
  claim: ""
  changes: [init_from, frames, randomization, task.critic_observations, task.rewards.velocity_forward.max_speed, task.rewards.overspeed.weight, task.rewards.fall.weight, algo.loc_bound]
randomization:
  nominal_share: 0.0  # every reset on soft ground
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
