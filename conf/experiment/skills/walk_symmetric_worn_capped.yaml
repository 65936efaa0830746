# @package _global_
# Skill recipe: policy:walk (walk_symmetric_steady) fine-tuned on worn servos (randomization=
# worn_servos) with the speed its reward pays for capped lower, 0.7 -> 0.6 m/s. On tired servos
# (physics=strict_servo) policy:walk falls forward as it speeds up, and training across the servo
# range at the same cap did not stop it (walk_symmetric_worn: 8/10): the gait must keep torque in
# reserve at its top speed, so the top speed it is paid for comes down.
# Target (issue 12): strict_servo >= 80 % of the speeds, at most one extra fall in 10, the
# training-physics walk >= 0.6 / 0.4 m/s.
defaults:
  - override /randomization: worn_servos
  - _self_

experiment:
  name: skills/walk_symmetric_worn_capped
  parent: skills/walk_symmetric_steady
  init_from_parent: true
  change: "from walk_symmetric_steady's result: randomization=worn_servos and velocity_forward.max_speed 0.7 -> 0.6, 3 M frames"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). 2026-12-22, AMD EPYC 2 vCPU, 3.0 M frames, 21.9 min beside one other training, seed 0, from policy:walk. Seed 7: 0.651 / 0.401 m/s, fell 0 / 0 (policy:walk: 0.779 / 0.463); strict_servo 0.475 / 0.331 (73 % / 83 %), fell 4/10 and 2/10 (policy:walk: 10 / 2); low_friction 0.626 / 0.317, fell 0 / 1; soft_contacts 0.619 / 0.376, fell 2 / 0. Seed 1000: 0.663 / 0.412, fell 0 / 1. The first recipe to stop most tired-servo falls, at 16 % of the nominal straight speed; still 4/10: not kept"
  claim: ""
  changes: [randomization, task.rewards.velocity_forward.max_speed, frames]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
frames: 3_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.2
  rewards:
    velocity_forward: {max_speed: 0.6}
    fall: {weight: -120.0}
    action_rate: {weight: -0.5}
  terminations:
    goal_reached: {time_out: true}
