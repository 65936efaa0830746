# @package _global_
# Skill recipe: skills/kick_from_thesis_pd_robust (policy:kick trained on under randomised ground
# and servos; it ended rougher and less accurate, and still fell 4/10 on soft ground) with the
# critic told each robot's drawn physics (task.critic_observations.physics: friction, contact
# time, stall torque, no-load speed), the policy not: an asymmetric critic, so the value of a
# state no longer averages over grounds the policy cannot see. Same start (policy:kick's run),
# same randomisation, same frames: the critic's input is the only change from that control.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /randomization: ground_and_servos
  - _self_

experiment:
  name: skills/kick_robust_critic
  parent: skills/kick_from_thesis_pd_steady
  init_from_parent: true
  change: "from kick_from_thesis_pd_steady's result: randomization=ground_and_servos (as kick_from_thesis_pd_robust) and the critic reads the drawn physics"
  note: "Measured before 2026-12-23 with bezlab-eval keeping the run's randomisation on: the training-physics figures are on fresh draws of its ranges, the held-out ones on the profile scaled again by each draw (re-measure with today's bezlab-eval). 2 M frames, 13.7 min beside one training (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from kick_from_thesis_pd_steady's run (policy:kick; init_from=its checkpoint, the critic fresh: its input grew by the four drawn factors, 10 critic-only updates): eval seed 7 1.35 m/s, 4/10 accurate, fell 5/10; seed 1000 1.35, 8/10, fell 2/10; held out soft_contacts (seed 7) 1.09 m/s, 1/10, fell 10/10 (its control kick_from_thesis_pd_robust, which kept its fitted critic: 1.40 / 1.62 m/s, 8 / 9 accurate, fell 1 / 0; soft 0.95, 0/10, fell 4/10): the fresh critic cost the actor more than the drawn physics gave the critic; not kept"
  claim: ""
  changes: [randomization, task.critic_observations.physics]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 2_000_000
task:
  episode_length_s: 5.5
  critic_observations:
    lin_vel: {}
    foot_contacts: {}
    physics: {}
  rewards:
    velocity_to_ball: {weight: 1.0, max_speed: 0.5, until_kicked: 0.05}
    ball_velocity_forward: {weight: 3.0, min_speed: 0.0, max_speed: 1.8}
    win: {weight: 0.2, bonus: 100.0, time_scaled: false}
    velocity_after_kick: {weight: -0.5, distance: 0.1}
    height_after_kick: {weight: -5.0, target: 0.32, distance: 0.1}
    alive: {weight: 0.3}
    upright: {weight: 0.2}
    fall: {weight: -1000.0}
    action_rate: {weight: -0.4}
  terminations:
    ball_in_goal: null
    too_far: null
