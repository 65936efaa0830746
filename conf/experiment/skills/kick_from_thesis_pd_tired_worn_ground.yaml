# @package _global_
# Skill recipe: policy:kick (skills/kick_from_thesis_pd_steady) trained twice as long as
# kick_from_thesis_pd_tired_worn_soft (2 M: tired servos fell 5/10) on tired, worn servos and soft,
# slippery ground (randomization=tired_worn_ground), the randomisation that made policy:walk_sturdy
# hold every held-out profile after 4 M frames. Evaluated with the randomisation off (bezlab-eval's default).
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /randomization: tired_worn_ground
  - _self_

experiment:
  name: skills/kick_from_thesis_pd_tired_worn_ground
  parent: skills/kick_from_thesis_pd_tired_worn_soft
  init_from_parent: false
  change: "kick_from_thesis_pd_tired_worn_soft on slippery ground too (randomization=tired_worn_ground), 4 M frames"
  note: "2026-12-23, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 4.0 M frames, 23.4 min beside one training (one thread each, sim.nthread=1), seed 0, from policy:kick; evaluated without its randomisation. Seed 7: 1.55 m/s, 9/10 accurate, fell 2/10; seed 1000: 1.60, 10/10, fell 1/10; leg |da| 0.075-0.076 (smoother than policy:kick), 5.9-6.4 % saturated. Held out (seed 7; every profile inside its draws): strict_servo 1.35 (87 %), 8/10, fell 6/10; low_friction 1.62, 10/10, fell 1/10; soft_contacts 1.55 (100 %), 2/10, fell 6/10. In training a quarter to a third of the episodes still ended in a fall at the end (term_rate/fall 0.22-0.35 over the run, 0.51 in its first eighth): the kick does not learn to stay up on the drawn servos and ground from its state alone; not kept"
  claim: ""
  changes: [randomization, frames, init_from]
init_from: policy:kick  # kick_from_thesis_pd_steady's result
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 4_000_000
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
