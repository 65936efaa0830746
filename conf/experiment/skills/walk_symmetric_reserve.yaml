# @package _global_
# Skill recipe: the shipped walk (skills/walk_symmetric_steady: 0.78 m/s straight, stands on soft
# and slippery ground held out; on tired servos, physics=strict_servo, it fell 10/10 straight, and
# its leg servos sit at the stall clip on 44-47 % of steps) trained on paying for the torque
# above 0.8 of stall (torque_reserve: what a tired servo still gives), so that the gait leaves the
# servos a reserve instead of being randomised into one (walk_symmetric_servos, _tired: slower
# and still falling). The physics stays nominal.
# Target (issue 12): >= 0.6 m/s straight, >= 0.4 m/s toward random goals, fell <= 1/10, leg |da|
# <= 0.10 and <= 14 % saturated; held out >= 80 % of every speed and at most one extra fall in 10.
experiment:
  name: skills/walk_symmetric_reserve
  parent: skills/walk_symmetric_steady
  init_from_parent: true
  change: "from walk_symmetric_steady's result: torque_reserve -1 (torque above 0.8 of stall), 2 M frames"
  note: ""
  claim: ""
  changes: [task.rewards.torque_reserve.weight]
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
    torque_reserve: {weight: -1.0}
  terminations:
    goal_reached: {time_out: true}
