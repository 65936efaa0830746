# @package _global_
# Skill recipe: kick_thesis_pd_ground (policy:kick_thesis_pd on randomised ground: 2.29 m/s, 9/10,
# fell 3/10; soft_contacts fell it 5/10) with the episode's drawn ground in its critic (a fresh one:
# policy:kick_thesis_pd ships none; trained alone for its first 10 updates) and the learning rate
# never above its start (lr_max 3e-4): the two changes that made the default-servo kick hold every held-out profile
# (skills/kick_from_thesis_pd_tired_worn_ground_privileged_slow).
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.3 m/s, >= 9/10 accurate, fell <= 2/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/kick_thesis_pd_ground_privileged_slow
  parent: skills/kick_thesis_pd_ground
  init_from_parent: false
  change: "kick_thesis_pd_ground from policy:kick_thesis_pd with the drawn ground in a fresh critic (10 critic-only updates) and the learning rate capped at its start (lr_max 3e-4)"
  note: "2026-12-24, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 1.5 M frames, 18.4 min beside one training (one thread each, sim.nthread=1; /usr/bin/time), seed 0, from policy:kick_thesis_pd under a fresh critic with the draws; evaluated without its randomisation. Seed 7: 2.08 m/s, 10/10 accurate, fell 0/10; seed 1000: 1.95, 10/10, fell 1/10; leg |da| 0.056-0.065. Held out (seed 7, both inside its draws): low_friction 1.54 (74 %), 10/10, fell 3/10 (policy:kick_thesis_pd: 9/10; kick_thesis_pd_ground: 3/10 over its own 3); soft_contacts 1.97 (95 %), 7/10, fell 7/10 (policy:kick_thesis_pd: 6/10): steadier on the nominal floor than kick_thesis_pd_ground (0/10 against 3/10), the soft ground not held at all; not kept"
  claim: ""
  changes: [task.critic_observations.physics, algo.lr_max, algo.critic_warmup, init_from]
init_from: policy:kick_thesis_pd  # the parent's start
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  lr_max: 3.0e-4  # the adaptive rate never above its start: a fine-tune moves by small steps
  critic_warmup: 10  # a fresh critic learns the policy's values before the policy moves
frames: 1_500_000
task:
  episode_length_s: 4.0
  critic_observations:
    lin_vel: {}
    foot_contacts: {}
    physics: {}  # the episode's drawn ground; the critic widened for it, at zero weight
  rewards:
    velocity_to_ball: {weight: 1.0, max_speed: 0.5, until_kicked: 0.05}
    ball_velocity_forward: {weight: 3.0, min_speed: 0.0, max_speed: 1.5}
    win: {weight: 0.2, bonus: 100.0, time_scaled: false}
    velocity_after_kick: {weight: -0.5, distance: 0.1}
    height_after_kick: {weight: -5.0, target: 0.32, distance: 0.1}
    alive: {weight: 0.3}
    upright: {weight: 0.2}
    fall: {weight: -600.0}
    action_rate: {weight: -0.4}
  terminations:
    ball_in_goal: null
    too_far: null
