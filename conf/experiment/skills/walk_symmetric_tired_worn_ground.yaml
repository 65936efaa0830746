# @package _global_
# Skill recipe: skills/walk_symmetric_tired_worn_soft (policy:walk on tired, worn servos and soft
# ground: no straight fall on either held out, but three random-goal falls in ten on slippery
# ground, which it never drew) with the floor friction drawn too (randomization=tired_worn_ground):
# every held-out profile inside its draws. Evaluated with the randomisation off (bezlab-eval's default).
# Target (issue 12): every held-out profile >= 80 % of the speeds, at most one extra fall in 10,
# the training-physics walk >= 0.6 / 0.4 m/s, fell <= 1/10.
defaults:
  - override /randomization: tired_worn_ground
  - _self_

experiment:
  name: skills/walk_symmetric_tired_worn_ground
  parent: skills/walk_symmetric_tired_worn_soft
  init_from_parent: false
  change: "walk_symmetric_tired_worn_soft on slippery ground too: randomization=tired_worn_ground"
  note: ""
  claim: ""
  changes: [randomization]
init_from: policy:walk  # walk_symmetric_steady's result
algo:
  symmetry_coef: 1.0
frames: 4_000_000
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
