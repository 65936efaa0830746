# @package _global_
# Skill recipe: kick_from_thesis_pd_tired_worn_ground_privileged_anneal (the learning rate's
# ceiling falling to lr_min over the fine-tune: training seeds 1 and 2 stopped falling on the
# nominal floor, but seed 1 aims 2/10, its kick 9.5 deg off the goal line on average) with a
# penalty for every step the ball's path points off the goal area (ball_out_of_bound, vector
# bound 0.1 rad: the 0.1 m goal seen from 1 m): the only aim signal was the win bonus.
# Evaluated with the randomisation off. Every held-out profile lies inside the draws: say so
# beside their numbers.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /randomization: tired_worn_ground
  - _self_

experiment:
  name: skills/kick_from_thesis_pd_tired_worn_ground_privileged_anneal_aimed
  parent: skills/kick_from_thesis_pd_tired_worn_ground_privileged_anneal
  init_from_parent: false
  change: "kick_from_thesis_pd_tired_worn_ground_privileged_anneal with -0.1 a step while the ball's path points more than 0.1 rad off the goal (ball_out_of_bound)"
  note: "2026-12-24, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 4.0 M frames, 20.8-20.9 min beside one training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), from policy:kick, its critic widened for the draws; evaluated without its randomisation. Training seed 1: seed 7 1.67 m/s, 10/10 accurate, fell 4/10 (1000: 1.62, 10/10, fell 0/10; 3.0 deg off the line against the parent's 9.5); leg |da| 0.14; strict_servo 1.47 (88 %), 9/10, fell 0/10; low_friction 1.57 (94 %), 10/10, fell 0/10; soft_contacts 1.34 (80 %), 5/10, fell 1/10. Training seed 3: seed 7 1.32, 10/10, fell 3/10 (1000: 1.43, 10/10, fell 3/10); leg |da| 0.145; strict_servo 1.32, 10/10, fell 3/10; low_friction 1.35, 9/10, fell 2/10; soft_contacts 1.04 (78 %), 6/10, fell 1/10. The penalty gives the aim back (seed 1: 2/10 -> 10/10) but not the nominal floor: both seeds fall 3-4/10 there, more than on the held-out profiles inside the draws; not kept"
  claim: ""
  changes: [task.rewards.ball_out_of_bound]
init_from: policy:kick  # kick_from_thesis_pd_steady's result
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
  lr_max: 3.0e-4  # the adaptive rate never above its start (it reached 6-9e-4 in the parent)
  lr_schedule: linear  # that ceiling falls to lr_min (1e-5) by the last frame
frames: 4_000_000
task:
  episode_length_s: 5.5
  critic_observations:
    lin_vel: {}
    foot_contacts: {}
    physics: {}  # the episode's drawn factors; the critic widened for them, at zero weight
  rewards:
    velocity_to_ball: {weight: 1.0, max_speed: 0.5, until_kicked: 0.05}
    ball_velocity_forward: {weight: 3.0, min_speed: 0.0, max_speed: 1.8}
    win: {weight: 0.2, bonus: 100.0, time_scaled: false}
    ball_out_of_bound: {weight: -0.1, mode: vector, bound: 0.1}  # the ball's displacement > 0.1 rad off the goal vector
    velocity_after_kick: {weight: -0.5, distance: 0.1}
    height_after_kick: {weight: -5.0, target: 0.32, distance: 0.1}
    alive: {weight: 0.3}
    upright: {weight: 0.2}
    fall: {weight: -1000.0}
    action_rate: {weight: -0.4}
  terminations:
    ball_in_goal: null
    too_far: null
