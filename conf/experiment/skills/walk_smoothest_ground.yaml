# @package _global_
# Skill recipe: skills/walk_smoothest_steady_more (shipped as policy:walk: 0.65 m/s straight,
# 0.41-0.49 toward random goals, leg |da| 0.078) trained on with the ground randomised
# (randomization=ground: floor friction 0.45-1.1, contact time constants 0.8-3x) and half of the
# goals straight ahead (0.2 before). Held out on soft ground (physics=soft_contacts, 2.5x, inside
# that range) its straight walk falls 10/10, 1.6 s in, pitched forward (22.7 deg against 16.9 on
# the training ground) and faster than on it (0.72 m/s): the feet sink and the torso tips over
# them; toward random goals, slower, it falls 2/10. The servos are left alone (ground_and_servos
# cost walk_arrive_robust 13 % of its straight speed).
# Target (issue 12, item 4): >= 80 % of every speed and at most one extra fall in 10 held out,
# the training-physics targets kept (>= 0.6 m/s straight, >= 0.4 toward random goals, fell <= 1/10,
# leg |da| <= 0.10, <= 14 % saturated).
defaults:
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_smoothest_ground
  parent: skills/walk_smoothest_steady_more
  init_from_parent: true
  change: "from walk_smoothest_steady_more's result: randomization=ground, straight share 0.2 -> 0.5, 2 M frames"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). 2 M frames, 12.0 min beside one training (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_smoothest_steady_more's run (init_from=its checkpoint): eval seed 1000 0.606 m/s straight, 0.287 toward random goals, fell 0/10 and 1/10; seed 7 0.621 / 0.173, fell 0 and 4; seed 2 (40) 0.606 / 0.326, fell 2/40 and 8/40; leg |da| 0.068, 5.5-5.9 % saturated. Held out (seed 7, soft_contacts and low_friction in-distribution): strict_servo 0.446 / 0.152, fell 9/10 and 5/10; low_friction 0.551 / 0.184, fell 0 and 3; soft_contacts 0.548 / 0.139, fell 8/10 and 6/10 (policy:walk: 0.722 / 0.396, 10/10 and 2/10): two fewer straight falls on soft ground for a walk toward random goals that lost 30-60 % of its speed and falls 4/10 on the nominal ground; not kept"
  claim: ""
  changes: [randomization, task.params.fixed_share, frames]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 0
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -120.0}
    action_rate: {weight: -0.5}
  terminations:
    goal_reached: {time_out: true}
