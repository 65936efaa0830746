# @package _global_
# Skill recipe: kick_from_thesis_pd_soft's result (policy:kick trained on soft ground: held soft and
# slippery ground, fell 5/10 on tired servos) trained on, on tired, worn servos and soft, slippery
# ground (randomization=tired_worn_ground): the ground first, the servos second.
# Evaluated with the randomisation off (bezlab-eval's default).
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /randomization: tired_worn_ground
  - _self_

experiment:
  name: skills/kick_from_thesis_pd_soft_tired_worn_ground
  parent: skills/kick_from_thesis_pd_soft
  init_from_parent: true
  change: "from kick_from_thesis_pd_soft's result: randomization=tired_worn_ground"
  note: "2026-12-23, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 2.0 M frames, 11.9 min beside one training (one thread each, sim.nthread=1), seed 0, from kick_from_thesis_pd_soft's run (init_from=its checkpoint: 4 M frames from policy:kick in all); evaluated without its randomisation. Seed 1000 (the end-of-run evaluation): 1.27 m/s, 3/10 accurate, fell 0/10; leg |da| 0.173, 1.6 % saturated. The servos drawn after the ground lost the aim (kick_from_thesis_pd_soft: 8/10 there) and a sixth of the speed: not kept, the held-out profiles not measured"
  claim: ""
  changes: [randomization]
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
