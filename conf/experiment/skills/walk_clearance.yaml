# @package _global_
# Skill recipe: the shipped walk (policy:walk, skills/walk_arrive_steady's result, its critic
# included) trained on with the swing foot paid for lifting: `foot_clearance` (in single support,
# the swing foot's lowest sole corner up to 3 cm). Held out, the walk falls 10/10 straight on soft
# ground (physics=soft_contacts) about 1.5 s in: there its stance foot sinks 9 mm instead of 3 and
# its swing foot's lowest corner travels only 10 mm above the floor, so the toe meets the ground.
# Target (issue 12, item 4): >= 80 % of every speed and at most one extra fall in 10 held out,
# the training-physics targets kept (>= 0.6 m/s straight, >= 0.4 toward random goals, fell <= 1/10).
experiment:
  name: skills/walk_clearance
  parent: skills/walk_arrive_steady
  init_from_parent: false
  change: "from policy:walk (its critic included): foot_clearance 0.5 (swing foot up to 3 cm), 2 M frames"
  note: "2 M frames, 16.3 min beside one to three trainings (AMD EPYC, one thread each), from policy:walk (its critic included): eval seed 1000 0.610 m/s straight, 0.387 toward random goals, fell 0/10 and 0/10; seed 7 0.616 / 0.373, fell 0 and 0; leg |da| 0.15, 17.3 % saturated (policy:walk: 0.661-0.667 / 0.398-0.429, 7.7 %). Held out (seed 7): soft_contacts 0.617 / 0.277, fell 2/10 and 3/10 (policy:walk: 10/10 and 4/10); low_friction 0.663 / 0.355, fell 0 and 0; strict_servo 0.428 / 0.274, fell 9/10 and 5/10: lifting the swing foot takes most of the straight falls on soft ground away, not the tired servos' falls, and costs 7-8 % of the speed; not shipped"
  claim: ""
  changes: [init_from, task.rewards.foot_clearance.weight]
init_from: policy:walk
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 0
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.3
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -60.0}
    foot_clearance: {weight: 0.5, height: 0.03}
  terminations:
    goal_reached: {time_out: true}
