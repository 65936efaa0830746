# @package _global_
# Skill recipe: kick_from_thesis_pd_tired_worn_ground_privileged_slow (the shipped kick_sturdy:
# from training seed 0 it meets the nominal and held-out kick, seeds 1-3 fall 2-6/10 on the
# nominal floor, their training falls rising over the last million frames) with the learning
# rate's ceiling falling linearly from 3e-4 to lr_min over the run (algo.lr_schedule: linear):
# the fine-tune's last updates polish the kick rather than move it.
# Evaluated with the randomisation off. Every held-out profile lies inside the draws: say so
# beside their numbers.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /randomization: tired_worn_ground
  - _self_

experiment:
  name: skills/kick_from_thesis_pd_tired_worn_ground_privileged_anneal
  parent: skills/kick_from_thesis_pd_tired_worn_ground_privileged_slow
  init_from_parent: false
  change: "kick_from_thesis_pd_tired_worn_ground_privileged_slow with the learning rate's ceiling falling linearly to lr_min over the run (lr_schedule linear)"
  note: "2026-12-24, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 4.0 M frames, 20.3-20.5 min beside one training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), from policy:kick, its critic widened for the draws; evaluated without its randomisation; the ceiling fell 3e-4 -> 1e-5; the training episodes' falls still rose over the last million frames (seed 1: 0.19-0.24 -> 0.29-0.38; seed 2: 0.24-0.31 -> 0.26-0.38). Training seed 1: seed 7 1.59 m/s, 2/10 accurate, fell 0/10 (1000: 1.62, 1/10, fell 0/10; the ball 9.5 deg off the goal line on average, pitch 16 deg); leg |da| 0.128, 2.8 % saturated; strict_servo 1.37 (86 %), 6/10, fell 3/10; low_friction 1.55 (98 %), 2/10, fell 0/10; soft_contacts 1.46 (92 %), 9/10, fell 1/10. Training seed 2: seed 7 1.72, 10/10, fell 0/10 (1000: 1.68-1.71, 10/10, fell 1/10; 1.9 deg off the line); leg |da| 0.091, 10.3 % saturated; strict_servo 1.57 (91 %), 8/10, fell 1/10; low_friction 1.67 (97 %), 10/10, fell 1/10; soft_contacts 1.55 (90 %), 5/10, fell 2/10 (within 5 s 7/10). Against the parent's seeds 1 and 2 (fell 2/10 and 5/10 on seed 7): neither falls on the nominal floor, seed 2 kicks faster (1.72 against 1.44) and keeps 90 % or more of it held out; seed 1 lost its aim (2/10). Training seed 0 (26.5 min beside one training and, for its first minutes, two evaluations): seed 7 1.71, 9/10, fell 0/10 (1000: 1.72, 10/10, fell 0/10); leg |da| 0.072, 6.9 % saturated; strict_servo 1.59 (93 %), 10/10, fell 0/10; low_friction 1.63 (95 %), 9/10, fell 1/10; soft_contacts 1.46 (85 %), 5/10, fell 0/10. Seed 1000 held out: strict_servo 1.58 (92 %), fell 0/10; low_friction 1.63 (95 %), fell 0/10; soft_contacts 1.51 (88 %), 8/10, fell 1/10: every target on seed 1000. Seed 5, 40 attempts: 1.69, 37/40, fell 1/40; strict_servo 1.58 (94 %), 39/40, 1/40; low_friction 1.62 (96 %), 37/40, 1/40; soft_contacts 1.48 (88 %), 30/40, fell 6/40 (policy:kick_sturdy on the same 40: 39/40 aimed, 0/40 nominal, 4/40 on soft ground): faster and smoother than the shipped kick, aims and holds soft ground a little worse; not shipped. Training seed 3 (26.7 min, the same): seed 7 1.22, 2/10, fell 0/10 (1000: 1.23, 1/10, fell 1/10); strict_servo 1.17, 7/10, fell 2/10; low_friction 1.25, 4/10, fell 2/10; soft_contacts 1.08, 9/10, fell 1/10: lost the kick. Over four seeds: nominal falls 0-1/10 on seed 7 each (the parent: 1, 2, 5, 4), but two of four lose the aim (2/10)"
  claim: ""
  changes: [algo.lr_schedule]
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
    velocity_after_kick: {weight: -0.5, distance: 0.1}
    height_after_kick: {weight: -5.0, target: 0.32, distance: 0.1}
    alive: {weight: 0.3}
    upright: {weight: 0.2}
    fall: {weight: -1000.0}
    action_rate: {weight: -0.4}
  terminations:
    ball_in_goal: null
    too_far: null
