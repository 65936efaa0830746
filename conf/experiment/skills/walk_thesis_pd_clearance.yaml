# @package _global_
# Skill recipe: the thesis-physics walk of skills/walk_thesis_pd_direct_fast (its result, its
# critic included: init_from_parent; shipped as policy:walk_thesis_pd until 2026-12-21) trained
# on with the swing foot paid for lifting: `foot_clearance` (in single support, the swing foot's
# lowest sole corner up to 3 cm). Held out on soft ground (physics=soft_contacts) it falls 10/10
# straight: its swing foot's lowest corner travels 9 mm above the floor on average while a soft
# floor lets the stance foot sink 9 mm.
# Target (issue 12, item 4): >= 80 % of every speed and at most one extra fall in 10 held out,
# the training-physics targets kept (>= 1.0 m/s straight, >= 0.55 toward random goals, fell <= 2/10).
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_clearance
  parent: skills/walk_thesis_pd_direct_fast
  init_from_parent: true
  change: "from policy:walk_thesis_pd (its critic included): foot_clearance 1.0 (swing foot up to 3 cm), 2 M frames"
  note: "2 M frames, 28.8 min beside one to three trainings (AMD EPYC, one thread each), from policy:walk_thesis_pd (its critic included): eval seed 1000 0.962 m/s straight, 0.554 toward random goals, fell 0/10 and 0/10; seed 7 0.961 / 0.515, fell 0 and 0; seed 2 (40) 0.954 / 0.643, fell 0/40 and 0/40; leg |da| 0.34, 23.5 % saturated (policy:walk_thesis_pd: 0.922-0.927 / 0.490-0.598, 14.5 %). Held out (seed 7): low_friction 0.932 / 0.452, fell 0 and 0; soft_contacts 0.172 / 0.106, fell 10/10 and 9/10 (policy:walk_thesis_pd: 0.462 / 0.244, 10/10 and 7/10): 4 % faster straight and 5-11 % toward random goals, but more saturated than issue 12's 14 % reference, and on soft ground it falls in the first second (its stiff drives bounce off the floor); not shipped"
  claim: ""
  changes: [task.rewards.foot_clearance.weight]
init_from: null  # the parent's result (init_from_parent); its 2026-12-21 run read it as policy:walk_thesis_pd
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -30.0}
    foot_clearance: {weight: 1.0, height: 0.03}
  terminations:
    goal_reached: {time_out: true}
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
