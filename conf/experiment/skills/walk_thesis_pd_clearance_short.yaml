# @package _global_
# Skill recipe: skills/walk_thesis_pd_clearance_narrow (shipped as policy:walk_thesis_pd: 0.98 m/s
# straight, 0.55-0.66 toward random goals) trained on with a shorter horizon (gamma 0.99 -> 0.98:
# 50 control steps, 0.83 s at 60 Hz, instead of 1.67 s). It cruises at 1.17-1.20 m/s but starts
# slowly (0.50 m/s over the first 0.5 s); the 2-m attempt is 1.9 s long, so the start is a quarter
# of it, and a shorter horizon weighs the next steps' speed more against the steps after.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_clearance_short
  parent: skills/walk_thesis_pd_clearance_narrow
  init_from_parent: true
  change: "from walk_thesis_pd_clearance_narrow's result: gamma 0.99 -> 0.98, 1.5 M frames"
  note: "1.5 M frames, 21.2 min beside two trainings (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_thesis_pd_clearance_narrow's run (init_from=its checkpoint): eval seed 1000 0.995 m/s straight, 0.589 toward random goals, fell 0/10 and 1/10; seed 7 1.003 / 0.563, fell 0 and 1; 40 attempts each: seed 2 1.002 / 0.664, fell 0/40 and 2/40; seed 1000 1.013 / 0.695, 0 and 0; seed 3 1.010 / 0.719, 0 and 0; seed 11 1.004 / 0.692, 0 and 0; leg |da| 0.30-0.31, 18.3-18.5 % saturated (walk_thesis_pd_clearance_narrow: 0.981-0.983 / 0.551-0.657, 20.4 %). From rest toward a goal 5 m ahead (10 robots, seed 7): 0.50 m/s over the first 0.5 s (as before), 1.17 over 0.75-1 s, 1.24-1.27 from 1 s on (1.17-1.20 before): the shorter horizon raised the cruise, not the start; 2 m after 1.96 s. Held out (seed 7): low_friction 0.962 / 0.506, fell 0 and 2; soft_contacts 0.238 / 0.351, fell 10/10 and 3/10. Shipped as policy:walk_thesis_pd (2026-12-21): 1.0 m/s straight reached on five of six evaluation seeds (0.995 on seed 1000's first 10 attempts, 1.013 on its 40). Trained again with seed=1 (the same start, 17.2 min beside one training): eval seed 1001 1.020 / 0.603, seed 7 1.031 / 0.534, seed 2 (40) 1.017 / 0.658, no straight fall in 60, 1 random-goal fall in 60, 21.5-22.1 % saturated: the straight gain holds on another training seed (its random goals on seed 7 2.9 % under 0.55)"
  claim: ""
  changes: [algo.gamma]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  init_from_std: 0.12
  gamma: 0.98
frames: 1_500_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -30.0}
    foot_clearance: {weight: 1.0, height: 0.03}
    action_l2: {weight: -0.1}
  terminations:
    goal_reached: {time_out: true}
