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
  note: "not yet run"
  claim: ""
  changes: [randomization.nominal_share]
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
init_from: policy:kick  # kick_from_thesis_pd_steady's result
algo:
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
