# @package _global_
# Skill recipe: kick_from_thesis_pd_tired_worn_ground_privileged_anneal (the learning rate's
# ceiling falling to lr_min over the fine-tune) with a quarter of the resets on the nominal
# physics (randomization.nominal_share 0.25). The nominal floor and servos are the draws' corner
# (gear friction, contact time at their lowest, fatigue near 1), which a uniform draw almost
# never reaches: training seeds fell 2-6/10 on it after the fine-tune that policy:kick did not.
# Evaluated with the randomisation off. Every held-out profile lies inside the draws: say so
# beside their numbers.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /randomization: tired_worn_ground
  - _self_

experiment:
  name: skills/kick_from_thesis_pd_tired_worn_ground_privileged_anneal_nominal
  parent: skills/kick_from_thesis_pd_tired_worn_ground_privileged_anneal
  init_from_parent: false
  change: "kick_from_thesis_pd_tired_worn_ground_privileged_anneal with a quarter of the resets on the nominal physics (randomization.nominal_share 0.25)"
  note: "2026-12-24, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 4.0 M frames, 20.8 min beside one training (seeds 1 and 3; one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), 23.8-24.1 min (seeds 0 and 2, beside one training and, for their first minutes, two evaluations), from policy:kick, its critic widened for the draws; evaluated without its randomisation. Training seed 0: seed 7 1.74 m/s, 10/10 accurate, fell 1/10 (1000: 1.68, 10/10, fell 1/10); leg |da| 0.117, 5.3 % saturated; strict_servo 1.56 (89 %), 9/10, fell 2/10; low_friction 1.73 (99 %), 10/10, fell 0/10; soft_contacts 1.46 (84 %), 9/10, fell 1/10. Training seed 1: seed 7 1.77, 9/10, fell 0/10 (1000: 1.76, 10/10, fell 0/10); leg |da| 0.088, 5.7 % saturated; strict_servo 1.61 (91 %), 8/10, fell 0/10; low_friction 1.72 (97 %), 9/10, fell 0/10; soft_contacts 1.60 (90 %), 9/10, fell 6/10. Training seed 2: seed 7 1.66, 9/10, fell 0/10 (1000: 1.58, 10/10, fell 1/10); leg |da| 0.084, 7.9 % saturated; strict_servo 1.53 (92 %), 10/10, fell 1/10; low_friction 1.59 (96 %), 10/10, fell 0/10; soft_contacts 1.41 (85 %), 5/10, fell 0/10. Training seed 3: seed 7 1.71, 10/10, fell 0/10 (1000: 1.69, 10/10, fell 2/10); leg |da| 0.130, 4.4 % saturated; strict_servo 1.57 (92 %), 10/10, fell 5/10; low_friction 1.66 (97 %), 10/10, fell 0/10; soft_contacts 1.47 (86 %), 6/10, fell 3/10. Against the parent recipe _slow's four seeds (nominal falls on seed 7 1, 2, 5, 4; 1.44-1.64 m/s): 0-1 falls on every seed, 1.66-1.77 m/s, aim 9-10/10, every speed 84 % or more held out; the falls held out are seed-dependent still. Training seed 2, the one that met the most of the targets on seeds 7 and 1000 (all but 9/10 aimed on 7), on a fresh evaluation seed, 5, 40 attempts: 1.65, 39/40, fell 6/40 on the nominal floor; strict_servo 1.48 (90 %), 39/40, fell 3/40; low_friction 1.56 (95 %), 40/40, 0/40; soft_contacts 1.39 (84 %), 29/40, 0/40 (policy:kick_sturdy on the same 40: fell 0/40 nominal, 1, 0 and 4/40 held out): not shipped. The seed-dependent falls (seeds 0 and 2 meet every held-out target on seed 7, seed 3 falls 5/10 on tired servos, seed 1 6/10 on soft ground)"
  claim: ""
  changes: [randomization.nominal_share]
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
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
