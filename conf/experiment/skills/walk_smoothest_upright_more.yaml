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
  note: "1.5 M frames, 8.6 min beside one training (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_smoothest_upright's run (init_from=its checkpoint): eval seed 1000 0.682 m/s straight, 0.444 toward random goals, fell 0/10 and 1/10; seed 7 0.691 / 0.390, fell 0 and 1; seed 2 (40) 0.688 / 0.462, fell 0/40 and 2/40; head pitch 11.5-11.7 degrees, leg |da| 0.068, 10.9 % saturated. Held out (seed 7): strict_servo 0.441 / 0.324, fell 2/10 and 4/10; low_friction 0.528 / 0.347, fell 0 and 2; soft_contacts 0.589 / 0.328, fell 10/10 and 6/10: faster straight than policy:walk (0.65) but its random goals under 0.4 on seed 7 again, and the soft-ground falls back; leaning 6 degrees less did not keep it up on soft ground; not kept"
  claim: ""
  changes: []
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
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
