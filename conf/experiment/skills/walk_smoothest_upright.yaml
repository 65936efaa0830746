# @package _global_
# Skill recipe: skills/walk_smoothest_steady_more (shipped as policy:walk: 0.65 m/s straight,
# 0.41-0.49 toward random goals, no fall in 90 straight attempts) trained on to lean less: it walks
# with the head pitched 17 degrees (the thesis's walk: 6), and on soft ground (physics=
# soft_contacts) it pitches to 23, speeds up and falls forward in 10/10 straight attempts, at
# 1.3-2.1 s. `flat_orientation` -3 pays for the torso's squared tilt (17 degrees: -0.26 a step;
# `upright`, a cosine, changes by 0.03 between 17 and 8 degrees and cannot tell them apart).
# Target (issue 12): >= 0.6 m/s straight, >= 0.4 m/s toward random goals, fell <= 1/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - _self_

experiment:
  name: skills/walk_smoothest_upright
  parent: skills/walk_smoothest_steady_more
  init_from_parent: true
  change: "from walk_smoothest_steady_more's result: flat_orientation -3 (the torso's squared tilt)"
  note: ""
  claim: ""
  changes: [task.rewards.flat_orientation]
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
