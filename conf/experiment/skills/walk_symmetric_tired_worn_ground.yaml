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
  note: "2026-12-23, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 4.0 M frames, 27.5 min beside one training (one thread each, sim.nthread=1), seed 0, from policy:walk; evaluated without its randomisation (bezlab-eval's default). Seed 7: 0.619 / 0.383 m/s, fell 0 / 0; seed 1000: 0.618 / 0.394, fell 0 / 0; walking on 0.651, fell 0/10; pitch 5.3 degrees; leg |da| 0.100, 0.1 % saturated. Held out (seed 7; every profile inside its draws): strict_servo 0.483 / 0.325 (78 % / 85 %), fell 0 / 0, walking on 0/10; low_friction 0.599 / 0.278 (97 % / 73 %), fell 0 / 1, walking on 0/10; soft_contacts 0.741 / 0.331 (120 % / 86 %), fell 0 / 1, walking on 0/10. No more than one fall in ten anywhere (the first walk here), but under 0.4 toward random goals in the training physics and under 80 % of two speeds held out (tired servos straight, slippery ground toward random goals): not shipped; it costs policy:walk 21 % of its straight speed"
  claim: ""
  changes: [randomization]
init_from: policy:walk  # walk_symmetric_steady's result
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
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
