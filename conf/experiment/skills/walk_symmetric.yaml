# @package _global_
# Skill recipe: skills/walk_smoothest_steady_more (shipped as policy:walk) trained on with the
# mirror-symmetry loss (algo.symmetry_coef, bezlab.objectives.symmetry): in the left-right
# mirrored state the policy should take the mirrored action. On policy:walk the gap between its
# mean action in the mirrored state and its mirrored mean action is 0.355 (mean square over the 16
# moving joints, actions in [-1, 1]; knees 0.88, ankle rolls 0.56; experiments/results/
# symmetry_gap.py, straight goal, seed 7): its gait is lopsided. Held out it falls on soft ground (10/10 straight) and on tired
# servos (4/10); a gait both legs share is the usual remedy (Yu, Turk and Liu 2018).
# Target (issue 12): >= 0.6 m/s straight, >= 0.4 m/s toward random goals, fell <= 1/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - _self_

experiment:
  name: skills/walk_symmetric
  parent: skills/walk_smoothest_steady_more
  init_from_parent: true
  change: "from walk_smoothest_steady_more's result: symmetry loss 1.0, 2 M frames"
  note: "2 M frames, 14.9 min beside one training (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_smoothest_steady_more's run (policy:walk; init_from=its checkpoint): the symmetry gap (experiments/results/symmetry_gap.py) fell from 0.355 to 0.007 (in training, on its batches: 0.71 -> 0.3 after 4 updates, 0.02 at the end), the training return from ~340 to ~170-250. Eval seed 1000 0.662 m/s straight, 0.441 toward random goals, fell 0/10 and 1/10; seed 7 0.664 / 0.317, fell 0 and 2; head pitch 20.4-20.6 degrees (17), leg |da| 0.073, 9.7-9.9 % saturated. Held out (seed 7): strict_servo 0.506 / 0.292, fell 10/10 and 5/10; low_friction 0.649 / 0.351, fell 0 and 1; soft_contacts 0.662 / 0.241, fell 10/10 and 7/10 (policy:walk: strict 4 and 3, soft 10 and 2): the mirrored gait leans further forward and falls more held out; not kept"
  claim: ""
  changes: [algo.symmetry_coef, frames]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 0
  symmetry_coef: 1.0
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.2
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -120.0}
    action_rate: {weight: -0.5}
  terminations:
    goal_reached: {time_out: true}
