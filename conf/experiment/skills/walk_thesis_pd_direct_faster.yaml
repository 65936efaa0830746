# @package _global_
# Skill recipe: skills/walk_thesis_pd_direct_fast once more, from its own result (the shipped
# thesis-physics walk since 2026-12-21, critic included): does the doubled velocity reward keep
# paying, or has it flattened as more frames of the old rewards did (walk_thesis_pd_arrive_more)?
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_faster
  parent: skills/walk_thesis_pd_direct_fast
  init_from_parent: true
  change: "walk_thesis_pd_direct_fast from its own result (policy:walk_thesis_pd since 2026-12-21), 1.5 M frames"
  note: "1.5 M frames, 11.4 min alone on both cores (AMD EPYC, sim.nthread=2 update_threads=2), from policy:walk_thesis_pd (walk_thesis_pd_direct_fast's result, its critic included): eval seed 7 0.940 m/s straight, 0.494 toward random goals, fell 0/10 and 0/10; seed 1000 0.930 / 0.549, fell 0 and 0; seed 2 (40) 0.946 / 0.603, fell 0/40 and 1/40; leg |da| 0.35, 19.5 % saturated (policy:walk_thesis_pd: 0.922-0.927 / 0.490-0.598, 14.5 % saturated): 1-2 % faster straight, the random goals as fast or faster, but more saturated than issue 12's 14 % reference; not shipped (found at the session's end)"
  claim: ""
  changes: [frames]
init_from: null  # the parent's result (init_from_parent); its 2026-12-21 run read it as policy:walk_thesis_pd
frames: 1_500_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
