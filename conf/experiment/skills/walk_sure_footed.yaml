# @package _global_
# Skill recipe: skills/walk_smoothest_steady_more (shipped as policy:walk) trained on with the
# three changes that each took some held-out falls away, together: the swing foot paid for
# lifting (foot_clearance 0.5 up to 3 cm: skills/walk_clearance fell 2/10 straight on soft ground
# instead of 10/10, its toe no longer catching the sunken floor), the torso's tilt penalised
# (flat_orientation -3: skills/walk_smoothest_upright fell 1/10 on tired servos instead of 4/10),
# and the ground randomised (randomization=ground: friction 0.45-1.1, contact time constants
# 0.8-3x; soft_contacts, 2.5x, and low_friction, 0.5, lie inside it: say so beside their numbers).
# Held out, policy:walk falls for real (torso down to 0.08-0.09 m, 1.3-3.0 s into the straight
# attempt on soft ground), not by a threshold crossed while walking.
# Target (issue 12): >= 0.6 m/s straight, >= 0.4 m/s toward random goals, fell <= 1/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_sure_footed
  parent: skills/walk_smoothest_steady_more
  init_from_parent: true
  change: "from walk_smoothest_steady_more's result: foot_clearance 0.5, flat_orientation -3, randomization=ground, 2 M frames"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). 2 M frames, 13.2 min beside one or two trainings (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_smoothest_steady_more's run (policy:walk; init_from=its checkpoint): eval seed 1000 0.650 m/s straight, 0.424 toward random goals, fell 0/10 and 0/10; seed 7 0.643 / 0.375, fell 0 and 0; head pitch 10.2 degrees (17), leg |da| 0.080, 8.9-9.0 % saturated. Held out (seed 7; soft_contacts and low_friction in-distribution): strict_servo 0.380 / 0.283, fell 2/10 and 2/10; low_friction 0.615 / 0.350, fell 0 and 0; soft_contacts 0.620 / 0.351, fell 6/10 and 5/10 (policy:walk: strict 0.444 / 0.342, fell 4 and 3; soft 0.722 / 0.396, 10 and 2): fewer straight falls on soft ground and tired servos, but still 6/10 on the soft ground it trained on, the tired servos' speed at 59 %, and toward random goals under 0.4 on seed 7; not kept"
  claim: ""
  changes: [frames, randomization, task.rewards.flat_orientation, task.rewards.foot_clearance.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 0
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.2
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -120.0}
    action_rate: {weight: -0.5}
    flat_orientation: {weight: -3.0}
    foot_clearance: {weight: 0.5, height: 0.03}
  terminations:
    goal_reached: {time_out: true}
