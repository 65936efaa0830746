# @package _global_
# Skill recipe: skills/walk_thesis_pd_clearance_short (shipped as policy:walk_thesis_pd: 1.0 m/s
# straight, 18 % of leg actions at their bound) trained on with the mirror-symmetry loss
# (algo.symmetry_coef, bezlab.objectives.symmetry). Its saturation is a lopsided posture (left hip
# roll at +bound on 58 % of steps, left ankle roll at -bound on 75 %, right hip yaw at -bound on 48 %:
# experiments/results/saturation_by_joint.py), and its mean action in the mirrored state differs
# from the mirrored mean action by 1.06 (mean square over the 16 moving joints, actions in [-1, 1];
# hip yaws 2.40; experiments/results/symmetry_gap.py, straight goal, seed 7): one leg holds a
# bound the other does not. Asking both legs for one gait asks it to
# leave that posture.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10, leg
# actions no rougher than the main job's walk (<= 14 % saturated).
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric
  parent: skills/walk_thesis_pd_clearance_short
  init_from_parent: true
  change: "from walk_thesis_pd_clearance_short's result: symmetry loss 1.0, 2 M frames"
  note: "2 M frames, 27.0 min beside two trainings (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_thesis_pd_clearance_short's run (policy:walk_thesis_pd; init_from=its checkpoint): eval seed 1000 1.001 m/s straight, 0.565 toward random goals, fell 0/10 and 0/10; seed 7 0.994 / 0.549, fell 0 and 0; leg |da| 0.27, 18.5-18.6 % saturated (policy:walk_thesis_pd: 18.3 %). The symmetry gap fell from 1.06 to 0.022, but the same three joints hold the same bounds (saturation_by_joint.py: left hip roll +bound 58.5 %, left ankle roll -bound 80 %, right hip yaw -bound 50 %): the policy is now mirror-equivariant, yet its gait still runs in one lopsided posture, whose mirror image it never visits (a symmetric policy with an asymmetric limit cycle). Held out (seed 7): low_friction 0.893 / 0.471, fell 1 and 1; soft_contacts 0.678 / 0.329, fell 7/10 and 4/10 (policy:walk_thesis_pd: 0.962 / 0.506, 0 and 2; 0.238 / 0.351, 10/10 and 3/10); not kept: saturation unchanged, speed on seed 7 under the targets"
  claim: ""
  changes: [algo.symmetry_coef, frames]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  init_from_std: 0.12
  gamma: 0.98
  symmetry_coef: 1.0
frames: 2_000_000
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
