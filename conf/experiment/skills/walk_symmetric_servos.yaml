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
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). 2 M frames, 18.1 min beside one training (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_symmetric_steady's run (policy:walk; init_from=its checkpoint): eval seed 7 0.668 m/s straight, 0.392 toward random goals, fell 0/10 and 0/10; seed 1000 0.670 / 0.407, fell 0 and 0; head pitch 1.9-2.0 degrees, leg |da| 0.081, 0.8 % saturated. Held out (seed 7; strict_servo in-distribution but for its friction loss): strict_servo 0.581 / 0.331, fell 8/10 and 2/10 (policy:walk: 10/10 and 2/10); low_friction 0.398 / 0.267 (60 % / 68 %), fell 0 and 0; soft_contacts 0.733 / 0.321, fell 4/10 and 2/10 (policy:walk: 0 and 2): 14 % slower nominally, worse on slippery and soft ground, and the tired servos still fell it. Which part of strict_servo fells policy:walk (seed 7, 10 straight attempts each): torque and speed at 0.8 alone 0/10, kp 15 alone 0/10, friction loss doubled alone 0/10, kp with friction loss 0/10, torque and speed with friction loss 4/10, torque and speed with kp 15 8/10: the weaker drive and the softer loop together, a corner these independent draws reach 0.4 % of the time; not kept"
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
