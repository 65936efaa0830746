# @package _global_
# Skill recipe: policy:walk_thesis_pd (skills/walk_thesis_pd_symmetric_narrow) trained on toward a
# goal 8 m ahead with falls costing ten times as much, -30 -> -300, and its std reset to 0.12 again.
# Toward the far goal at fall -30 (skills/walk_thesis_pd_symmetric_far) and with the speed capped
# (_far_capped) it sped up to 1.15-1.17 m/s and fell more: a late fall in a long episode cost it
# less than the speed paid. At -300 a fall costs about 50 steps of the top velocity reward.
# Target (issue 12): >= 1.0 / 0.55 m/s, fell <= 2/10 toward the 2 m and the random goals, and no
# fall walking on for the whole 10 s episode.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_far_steady
  parent: skills/walk_thesis_pd_symmetric_narrow
  init_from_parent: true
  change: "from walk_thesis_pd_symmetric_narrow's result (policy:walk_thesis_pd): the straight goal 8 m ahead, fall -30 -> -300, 2 M frames"
  note: "2026-12-22, AMD EPYC 2 vCPU, 2.0 M frames, 22.8 min beside one other training, seed 0, from policy:walk_thesis_pd. Seed 7: 1.148 / 0.503 m/s, fell 0/10 and 1/10, walking on for the episode 1.174 m/s, fell 0/10 (policy:walk_thesis_pd: 1.031 / 0.549, fell 0 / 0, walking on 10/10); seed 1000: 1.151 / 0.559, fell 0 / 0, walking on 2/10; seed 2 (40): 1.149 / 0.634, fell 4/40 and 0/40, walking on 1/40 (policy:walk_thesis_pd: 1.020 / 0.672, 4 / 1, walking on 40/40); 3.3 % saturated, leg |da| 0.33. Held out (seed 7): low_friction 1.151 / 0.448, fell 5/10 and 0/10 (policy:walk_thesis_pd: 1/10); soft_contacts 0.970 / 0.328, fell 10/10 and 4/10. The first thesis-physics walk that keeps walking past its 2 m goal; random goals 0.503 on seed 7 and five low-friction falls"
  claim: ""
  changes: [task.params.distance, task.rewards.fall.weight, frames]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
  gamma: 0.98
  init_from_std: 0.12
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
    distance: 8.0
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -300.0}
  terminations:
    goal_reached: {time_out: true}
