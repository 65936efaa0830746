# @package _global_
# Skill recipe: skills/walk_arrive_robust (the shipped walk fine-tuned under
# randomization=ground_and_servos: held out it fell less on tired servos, 3/10 instead of 10/10,
# but still 8/10 on soft contacts, and it lost 13 % of its straight speed) with a privileged
# critic that reads each robot's drawn physics (task.critic_observations.physics: friction,
# contact time, stall torque, no-load speed) beside its true velocity and sole contacts. Under a
# randomised ground the same state is worth different returns; a critic that cannot tell the
# grounds apart averages them, and the policy's advantages are noise where it matters.
# Target (issue 12, item 4): >= 80 % of every speed and at most one extra fall in 10 held out,
# the training-physics targets kept (>= 0.6 m/s straight, >= 0.4 toward random goals, fell <= 1/10).
defaults:
  - override /randomization: ground_and_servos
  - _self_

experiment:
  name: skills/walk_robust_critic
  parent: skills/walk_arrive_robust
  init_from_parent: false
  change: "walk_arrive_robust with a critic that reads the drawn physics, the true velocity and the sole contacts"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). 2 M frames, 18.7 min beside two or three trainings (AMD EPYC, one thread each), from policy:walk: training physics, eval seed 1000 0.545 m/s straight, 0.356 toward random goals, fell 0/10 and 0/10; seed 7 0.558 / 0.350, fell 0 and 0 (walk_arrive_robust: 0.576 / 0.339). Held out (seed 7, in-distribution): strict_servo 0.464 / 0.264, fell 7/10 and 6/10; soft_contacts 0.431 / 0.232, fell 6/10 and 7/10; low_friction 0.611 / 0.325, fell 0 and 1 (walk_arrive_robust: 3/10 and 4/10, 8/10 and 5/10): the critic that knows the physics does not make the policy hold it; not kept"
  claim: ""
  changes: [init_from, algo.critic_warmup, task.critic_observations]
init_from: policy:walk
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.3
  critic_observations:
    lin_vel: {}
    foot_contacts: {}
    physics: {}
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -60.0}
  terminations:
    goal_reached: {time_out: true}
