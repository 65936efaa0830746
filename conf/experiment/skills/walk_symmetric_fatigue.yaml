# @package _global_
# Skill recipe: the shipped walk (skills/walk_symmetric_steady) trained on with servos that tire
# together (randomization=tired_servos: one fatigue draw, 0.7-1.05, scales the position gain,
# stall torque and no-load speed at once). policy:walk falls on physics=strict_servo only where
# the weaker drive meets the softer loop (torque and speed 0.8 with kp 0.75: 8/10 straight falls;
# each alone 0/10), a corner that walk_symmetric_servos' independent draws reached 0.4 % of the
# time; here every draw below 0.8 is that corner. strict_servo lies inside this range but for its
# doubled friction loss: say so beside its numbers.
# Target (issue 12): >= 0.6 m/s straight, >= 0.4 m/s toward random goals, fell <= 1/10, leg |da|
# <= 0.10 and <= 14 % saturated; held out >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /randomization: tired_servos
  - _self_

experiment:
  name: skills/walk_symmetric_fatigue
  parent: skills/walk_symmetric_steady
  init_from_parent: true
  change: "from walk_symmetric_steady's result: randomization=tired_servos (one fatigue draw scales gain, torque and speed together), 2 M frames"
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
