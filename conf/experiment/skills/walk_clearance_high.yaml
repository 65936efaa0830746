# @package _global_
# Skill recipe: skills/walk_clearance (the shipped walk paid for lifting its swing foot up to
# 3 cm: held out on soft ground, physics=soft_contacts, it fell 2/10 straight instead of 10/10
# and 3/10 toward random goals) trained on with the lift paid twice as much and up to 4 cm.
# Target (issue 12, item 4): >= 80 % of every speed and at most one extra fall in 10 held out,
# the training-physics targets kept (>= 0.6 m/s straight, >= 0.4 toward random goals, fell <= 1/10).
experiment:
  name: skills/walk_clearance_high
  parent: skills/walk_clearance
  init_from_parent: true
  change: "from walk_clearance's result: foot_clearance 0.5 -> 1.0 and up to 4 cm, 1.5 M frames"
  note: "1.5 M frames, 14.3 min beside two trainings (AMD EPYC, one thread each), from walk_clearance's run: eval seed 1000 0.622 m/s straight, 0.411 toward random goals, fell 0/10 and 0/10; seed 7 0.617 / 0.358, fell 0 and 1; 21.5 % saturated. Held out (seed 7): strict_servo 0.426 / 0.274, fell 0/10 and 3/10 (walk_clearance: 9/10 and 5/10); soft_contacts 0.666 / 0.278, fell 10/10 and 2/10 (walk_clearance: 2/10 and 3/10); low_friction 0.664 / 0.283, fell 0 and 2: the held-out falls move between profiles from one fine-tune to the next (the tired servos' straight falls gone, the soft ground's back), so neither is held; rougher (21.5 % saturated); not shipped"
  claim: ""
  changes: [frames, init_from, task.rewards.foot_clearance.height, task.rewards.foot_clearance.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 0
frames: 1_500_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.3
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -60.0}
    foot_clearance: {weight: 1.0, height: 0.04}
  terminations:
    goal_reached: {time_out: true}
