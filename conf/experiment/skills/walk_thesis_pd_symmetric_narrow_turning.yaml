# @package _global_
# Skill recipe: policy:walk_thesis_pd (skills/walk_thesis_pd_symmetric_narrow's result: 1.031 m/s
# straight, 0.549 toward random goals on seed 7, 0.001 under the issue's 0.55) trained on with
# random goals on 70 % of the episodes instead of half, by small steps (the adaptive learning
# rate never above its start and falling to 1e-5 by the last frame, as the fine-tunes that kept
# the default-servo kick). The same goal share on the far walk (walk_thesis_pd_symmetric_far_steady_turning,
# at full rate) bought 0.03 m/s toward random goals and lost straight falls.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_narrow_turning
  parent: skills/walk_thesis_pd_symmetric_narrow
  init_from_parent: false
  change: "from policy:walk_thesis_pd (the parent's result): random goals on 70 % of the episodes (fixed_share 0.5 -> 0.3), the learning rate capped at its start and annealed, 1 M frames"
  note: "2026-12-24, AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 1.0 M frames, 5.9 min with its evaluation beside one training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from policy:walk_thesis_pd. Seed 7: 1.038 m/s straight, 0.527 toward random goals (policy:walk_thesis_pd 0.549), fell 0/10 and 1/10; seed 1000: 1.026 / 0.596 (0.585), fell 0 and 0; leg |da| 0.34, 2.7 % saturated, 11.6 touchdowns a second; walking on for the episode it still falls 10/10. Held out (seed 7): low_friction 0.992 / 0.497, fell 3/10 and 1/10 (policy:walk_thesis_pd: 1 and 0); soft_contacts 1.045 / 0.368, fell 10/10 and 3/10. More random goals did not make it faster toward them on seed 7 and cost slippery-ground falls: not kept"
  claim: ""
  changes: [algo.lr_max, algo.lr_schedule, frames, init_from, task.params.fixed_share]
init_from: policy:walk_thesis_pd  # walk_thesis_pd_symmetric_narrow's result, shipped
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
  gamma: 0.98
  init_from_std: 0.12
  lr_max: 3.0e-4  # the adaptive rate never above its start: a fine-tune moves by small steps
  lr_schedule: linear  # that ceiling falls to lr_min (1e-5) by the last frame
frames: 1_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.3
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
