# @package _global_
# Skill recipe: skills/walk_smoothest_upright (head pitch 17 -> 10.4 degrees, 0.665 m/s straight,
# tired servos 1 straight fall in 10 and 3 in 40 where policy:walk fell 4/10, but 0.387-0.427
# toward random goals with 3 falls in 40, where policy:walk made 0.41-0.49 with none) trained on
# with the same rewards for 1.5 M frames more: does the turning walk win back its speed?
# Target (issue 12): >= 0.6 m/s straight, >= 0.4 m/s toward random goals, fell <= 1/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - _self_

experiment:
  name: skills/walk_smoothest_upright_more
  parent: skills/walk_smoothest_upright
  init_from_parent: true
  change: "walk_smoothest_upright once more, from its own result, 1.5 M frames"
  note: ""
  claim: ""
  changes: []
init_from: null  # the parent's result (init_from_parent)
algo:
  critic_warmup: 0
frames: 1_500_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.2
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -120.0}
    action_rate: {weight: -0.5}
    flat_orientation: {weight: -3.0}
  terminations:
    goal_reached: {time_out: true}
