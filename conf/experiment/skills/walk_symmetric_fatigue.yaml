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
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). 2 M frames, 32.3 min beside two to four trainings (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_symmetric_steady's run (policy:walk; init_from=its checkpoint): eval seed 7 0.573 m/s straight, 0.353 toward random goals, fell 0/10 and 1/10; seed 1000 0.552 / 0.387, fell 0 and 1; head pitch 2.1 degrees, leg |da| 0.092-0.094, 0.1 % saturated. Held out (seed 7; strict_servo in-distribution but for its friction loss): strict_servo 0.487 / 0.325, fell 6/10 and 2/10 (policy:walk: 10 and 2); low_friction 0.576 / 0.291, fell 0 and 1; soft_contacts 0.532 / 0.281, fell 1/10 and 2/10: a quarter slower everywhere, under the 0.6 / 0.4 training targets, and the tired servos still fell it 6/10 straight, though every draw under 0.8 had been that corner (bar the friction loss); not kept"
  claim: ""
  changes: [randomization]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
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
