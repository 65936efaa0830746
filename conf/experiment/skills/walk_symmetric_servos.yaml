# @package _global_
# Skill recipe: the shipped walk (skills/walk_symmetric_steady: 0.78 m/s straight, stands on soft
# and slippery ground held out, but on tired servos, physics=strict_servo, it fell 10/10 straight)
# trained on with only the servos randomised (randomization=servos: position gain 0.7-1.05, stall
# torque and no-load speed 0.75-1.05; the ground nominal, unlike walk_symmetric_tired, whose
# ground randomisation cost the random-goal walk half its speed). strict_servo lies inside these
# ranges but for its doubled friction loss: say so beside its numbers.
# Target (issue 12): >= 0.6 m/s straight, >= 0.4 m/s toward random goals, fell <= 1/10, leg |da|
# <= 0.10 and <= 14 % saturated; held out >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /randomization: servos
  - _self_

experiment:
  name: skills/walk_symmetric_servos
  parent: skills/walk_symmetric_steady
  init_from_parent: true
  change: "from walk_symmetric_steady's result: randomization=servos, 2 M frames"
  note: ""
  claim: ""
  changes: [randomization]
init_from: null  # the parent's result (init_from_parent)
algo:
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
