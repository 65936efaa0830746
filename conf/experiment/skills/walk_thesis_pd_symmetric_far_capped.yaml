# @package _global_
# Skill recipe: skills/walk_thesis_pd_symmetric_far (toward a goal 8 m ahead: 1.17 m/s straight but
# fell 3/10 toward the 2 m goal and 4/10 walking on for the whole episode, seed 7) with the speed
# its reward pays for capped lower, 1.5 -> 1.25 m/s, and falls costing twice as much. Its walk
# keeps accelerating past 1.2 m/s and falls forward; 1.25 m/s still leaves the 2 m attempt's
# average, which starts at rest, above 1.0 m/s.
# Target (issue 12): >= 1.0 / 0.55 m/s, fell <= 2/10 toward the 2 m and the random goals, and no
# fall walking on for the whole 10 s episode.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_far_capped
  parent: skills/walk_thesis_pd_symmetric_far
  init_from_parent: true
  change: "from walk_thesis_pd_symmetric_far's result: velocity_forward.max_speed 1.5 -> 1.25, fall -30 -> -60"
  note: "2026-12-22, AMD EPYC 2 vCPU, 2.0 M frames, 22.0 min beside one other training, seed 0, from skills/walk_thesis_pd_symmetric_far's run. Seed 7: 1.157 / 0.492 m/s, fell 2/10 and 1/10, walking on for the episode 1.172 m/s, fell 5/10; seed 1000: 1.151 / 0.569, fell 5 / 0, walking on 7/10. The cap did not slow it (1.15-1.17 m/s, as before) and the falls did not come down: not kept"
  claim: ""
  changes: [task.rewards.velocity_forward.max_speed, task.rewards.fall.weight]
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
    distance: 8.0
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.25}
    fall: {weight: -60.0}
  terminations:
    goal_reached: {time_out: true}
