# @package _global_
# Skill recipe: skills/walk_thesis_pd_clearance (the shipped thesis-physics walk paid for lifting
# its swing foot: 0.95-0.96 m/s straight, 0.52-0.64 toward random goals, no fall in 120 attempts,
# but 23.5 % of its leg actions at the bound, against issue 12's 14 % reference) trained on with
# the squared action penalised (action_l2 -0.1): joint targets kept off their bounds.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10, and no
# rougher than the reference (leg |da| 0.10, 14 % saturated).
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_clearance_calm
  parent: skills/walk_thesis_pd_clearance
  init_from_parent: true
  change: "from walk_thesis_pd_clearance's result: action_l2 -0.1, 1.5 M frames"
  note: "1.5 M frames, 24.9 min beside two trainings (AMD EPYC, one thread each), from walk_thesis_pd_clearance's run: eval seed 7 0.991 m/s straight, 0.533 toward random goals, fell 0/10 and 0/10; seed 1000 0.989 / 0.553, fell 0 and 0; seed 2 (40) 0.986 / 0.638, fell 0/40 and 0/40; leg |da| 0.32, 23 % saturated (walk_thesis_pd_clearance: 0.954-0.962 / 0.515-0.643, 23.5 %). Held out (seed 7): low_friction 0.955 / 0.446, fell 0 and 1; soft_contacts 0.209 / 0.180, fell 10/10 and 7/10: 3 % faster, the fastest thesis-physics walk yet (1 % under 1.0 m/s straight), but the penalty did not move the saturation (23 % against the 14 % reference) and soft ground still fells it; not shipped"
  claim: ""
  changes: [frames, task.rewards.action_l2.weight]
init_from: null  # the parent's result (init_from_parent)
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
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
