# @package _global_
# Skill recipe: skills/walk_smoothest_steady_more (shipped as policy:walk) trained on with the
# mirror-symmetry loss (algo.symmetry_coef, bezlab.objectives.symmetry): in the left-right
# mirrored state the policy should take the mirrored action. Measured on policy:walk (seed 7, 32
# robots, 150 steps) its mean action in the mirrored state differs from the mirrored mean action
# by 0.57 (mean square over the 16 moving joints, actions in [-1, 1]): its gait is lopsided,
# both hip yaws held at +bound. Held out it falls on soft ground (10/10 straight) and on tired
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
  note: ""
  claim: ""
  changes: [algo.symmetry_coef, frames]
init_from: null  # the parent's result (init_from_parent)
algo:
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
