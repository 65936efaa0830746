# @package _global_
# Skill recipe: skills/walk_thesis_pd_clearance (the shipped thesis-physics walk paid for lifting
# its swing foot: 0.96 m/s straight, 0.52-0.55 toward random goals) trained on with the ground
# randomised (randomization=ground: floor friction 0.45-1.1, contact time constants 0.8-3x).
# Held out on soft ground (physics=soft_contacts, inside that range) it falls 10/10 straight
# 0.4-1.0 s after the start: the stiff PD drives push off a soft floor and the robot bounces
# (torso up from 0.326 to 0.340 m in 0.25 s), then tips over.
# Target (issue 12, item 4): >= 80 % of every speed and at most one extra fall in 10 held out,
# the training-physics targets kept (>= 1.0 m/s straight, >= 0.55 toward random goals, fell <= 2/10).
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_clearance_ground
  parent: skills/walk_thesis_pd_clearance
  init_from_parent: true
  change: "from walk_thesis_pd_clearance's result: randomization=ground, 2 M frames"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). 2 M frames, 30.8 min beside one or two trainings (AMD EPYC, one thread each), from walk_thesis_pd_clearance's run: eval seed 1000 0.916 m/s straight, 0.429 toward random goals, fell 0/10 and 1/10; seed 7 0.904 / 0.440, fell 0 and 1; leg |da| 0.39, 22.5 % saturated. Held out (seed 7, in-distribution): soft_contacts 0.546 / 0.315, fell 6/10 and 5/10 (walk_thesis_pd_clearance: 0.172 / 0.106, 10/10 and 9/10); low_friction 0.804 / 0.371, fell 1 and 1: the randomised ground takes a few soft-ground falls away and costs 5 % of the straight speed and 15-20 % toward random goals; not kept"
  claim: ""
  changes: [randomization]
init_from: null  # the parent's result (init_from_parent)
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
