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
  note: "2 M frames, 23.3 min beside two or three trainings (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_symmetric_steady's run (policy:walk; init_from=its checkpoint): eval seed 7 0.648 m/s straight, 0.386 toward random goals, fell 0/10 and 1/10; head pitch 6.3 degrees, leg |da| 0.059, 4.1 % saturated; the term per step 0.355 -> 0.201, leg steps at the stall clip 46.9 -> 24.4 % straight (servo_load.py). Held out (seed 7): strict_servo 0.503 / 0.356, fell 10/10 and 4/10 (policy:walk: 10 and 2); low_friction 0.510 / 0.350, fell 0 and 0; soft_contacts 0.628 / 0.328, fell 0 and 1: half the time at the clip, and the tired servos fell it as often; not kept"
  claim: ""
  changes: [task.rewards.torque_reserve.weight]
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
    torque_reserve: {weight: -1.0}
  terminations:
    goal_reached: {time_out: true}
