# @package _global_
# Skill recipe: kick_from_thesis_pd_tired_worn_ground_privileged (policy:kick on tired, worn servos
# and soft, slippery ground, the draws in its critic: 1.79 m/s, 10/10, fell 2/10; tired servos fell
# it 12/40 against 4/40, 9/10 within 5.5 s) with the fatigue drawn from 0.65-1.0 (from 0.7-1.05):
# strict_servo (gain 0.75, torque and speed 0.8, friction 2x) moves from the weakest 29 % of the
# draws to the weakest 43 %, so the kick trains more on the servos that fell it.
# Evaluated with the randomisation off. Every held-out profile lies inside the draws: say so
# beside their numbers.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /randomization: tired_worn_ground
  - _self_

experiment:
  name: skills/kick_from_thesis_pd_tired_worn_ground_privileged_weaker
  parent: skills/kick_from_thesis_pd_tired_worn_ground_privileged
  init_from_parent: false
  change: "kick_from_thesis_pd_tired_worn_ground_privileged with the fatigue drawn from 0.65-1.0 (from 0.7-1.05)"
  note: "2026-12-24, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 4.0 M frames, 20.7 min beside one training (one thread each, sim.nthread=1; /usr/bin/time), seed 0, from policy:kick, its critic widened for the draws; evaluated without its randomisation. Seed 7: 1.30 m/s, 7/10 accurate, fell 4/10; seed 1000: 1.36, 8/10, fell 2/10; leg |da| 0.095-0.098. Held out (seed 7; every profile inside its draws): strict_servo 1.11 (85 %), 6/10, fell 3/10; low_friction 1.36, 6/10, fell 2/10; soft_contacts 0.95 (73 %), 5/10, fell 4/10. Its training episodes fell 0.19-0.39 of the time after its first tenth (the parent: 0.19-0.45): more tired servos in the draws made a weaker kick that falls more on every profile; not kept"
  claim: ""
  changes: [randomization.fatigue]
init_from: policy:kick  # kick_from_thesis_pd_steady's result
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 4_000_000
randomization:
  fatigue: {dist: uniform, low: 0.65, high: 1.0}  # from 0.7-1.05: more of the tired servos that fell the parent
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
