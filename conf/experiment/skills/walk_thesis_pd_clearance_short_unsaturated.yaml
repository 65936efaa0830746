# @package _global_
# Skill recipe: skills/walk_thesis_pd_clearance_short (shipped as policy:walk_thesis_pd: 1.00-1.01
# m/s straight, 0.56-0.72 toward random goals, but 18 % of its leg actions at the bound against
# issue 12's 14 % reference) trained on with the saturation itself penalised: `action_saturated`
# pays -3 times the share of joints at |a| >= 0.99, the quantity bezlab-eval reports. The squared
# action (`action_l2` -0.3, `_short_calmer`) took only a tenth of it away: it weighs a joint at
# 0.9 almost as much as one at the bound, so it slowed the walk more than it unsaturated it.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10, <= 14 %
# saturated.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_clearance_short_unsaturated
  parent: skills/walk_thesis_pd_clearance_short
  init_from_parent: true
  change: "from walk_thesis_pd_clearance_short's result: action_saturated -3 (the share of joints at the bound)"
  note: "1.5 M frames, 17.5 min beside one or two trainings (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_thesis_pd_clearance_short's run (init_from=its checkpoint): eval seed 1000 0.996 m/s straight, 0.566 toward random goals, fell 0/10 and 0/10; seed 7 0.997 / 0.533, fell 0 and 0; seed 2 (40) 0.981 / 0.644, fell 0/40 and 1/40; 17.0-17.4 % saturated (policy:walk_thesis_pd: 18.3 %): a twentieth of the saturation gone for 1-2 % of the speed, under 1.0 straight on all three seeds; not kept. The saturation is three joints resting at one bound (experiments/results/saturation_by_joint.py: left hip roll at +bound 58 %, left ankle roll at -bound 75 %, right hip yaw at -bound 48 % of steps), a posture held at the range's end, not bang-bang"
  claim: ""
  changes: [task.rewards.action_saturated]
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
    action_saturated: {weight: -3.0, bound: 0.99}
  terminations:
    goal_reached: {time_out: true}
