# @package _global_
# Skill recipe: skills/walk_smoothest_steady_more (shipped as policy:walk: 0.65 m/s straight,
# 0.41-0.49 toward random goals) paid for lifting its swing foot (foot_clearance 0.5, up to 3 cm).
# Held out on soft ground its straight walk falls 10/10, 1.6 s in, pitched forward; the walk
# before it, given the same reward (skills/walk_clearance), fell there 2/10 instead of 10/10,
# for 7-8 % of its speed.
# Target (issue 12, item 4): >= 80 % of every speed and at most one extra fall in 10 held out,
# the training-physics targets kept (>= 0.6 m/s straight, >= 0.4 toward random goals, fell <= 1/10,
# leg |da| <= 0.10, <= 14 % saturated).
experiment:
  name: skills/walk_smoothest_clearance
  parent: skills/walk_smoothest_steady_more
  init_from_parent: true
  change: "from walk_smoothest_steady_more's result: foot_clearance 0.5 (swing foot up to 3 cm), 2 M frames"
  note: "2 M frames, 12.2 min beside one training (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_smoothest_steady_more's run (init_from=its checkpoint): eval seed 1000 0.511 m/s straight, 0.407 toward random goals, fell 0/10 and 0/10; seed 7 0.502 / 0.375, fell 1 and 0; leg |da| 0.070, 7.4-7.7 % saturated. Held out (seed 7): soft_contacts 0.645 / 0.311, fell 7/10 and 4/10; strict_servo 0.437 / 0.289, fell 10/10 and 4/10 (policy:walk: soft 0.722 / 0.396, 10/10 and 2/10): lifting the foot cost a fifth of the straight speed and kept most soft-ground falls; on soft ground this walk, like the shipped one, goes faster than on the training floor (0.645 against 0.502) and falls forward; not kept"
  claim: ""
  changes: [task.rewards.foot_clearance.weight, frames]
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
    foot_clearance: {weight: 0.5, height: 0.03}
  terminations:
    goal_reached: {time_out: true}
