# @package _global_
# Skill recipe: skills/walk_thesis_pd_symmetric_ground_more's result (3 M frames on randomised
# ground: soft ground still 7/10 straight falls, with the fall costing 30 against a velocity weight
# of 4) trained on with the fall four times dearer (-120, as policy:walk_sturdy's recipe).
# Target (issue 12): held out >= 80 % of every speed and at most one extra fall in 10, the
# training-physics walk >= 1.0 / 0.55 m/s.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_ground_careful
  parent: skills/walk_thesis_pd_symmetric_ground_more
  init_from_parent: true
  change: "from walk_thesis_pd_symmetric_ground_more's result: fall weight -30 -> -120, 2 M frames"
  note: "2026-12-23, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 2.0 M frames, 25.5 min beside one training (one thread each, sim.nthread=1), seed 0, from walk_thesis_pd_symmetric_ground_more's run (init_from=its checkpoint: 5 M frames on the randomised ground in all); evaluated without its randomisation. Seed 7: 0.834 / 0.484 m/s, fell 0 / 1; seed 1000: 0.826 / 0.526, fell 0 / 0; walking on 1.06 m/s, fell 10/10; leg |da| 0.354, 0.9 % saturated. Held out (seed 7, both inside its draws): low_friction 0.806 / 0.421 (97 % / 87 %), fell 1 / 1; soft_contacts 0.927 / 0.410 (111 % / 85 %), fell 4 / 1 (from 7 / 2). The dearer fall took soft ground's straight falls from 7 to 4 in 10 and a fifth of the straight speed everywhere (under the 1.0 m/s target): not kept"
  claim: ""
  changes: [frames, task.rewards.fall.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
  gamma: 0.98
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -120.0}
  terminations:
    goal_reached: {time_out: true}
