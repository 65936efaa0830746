# @package _global_
# Skill recipe: kick_from_thesis_pd_tired_worn_ground_privileged (policy:kick, 4 M frames on tired,
# worn servos and soft, slippery ground with the draws in its critic: 1.79 m/s, 10/10, fell 2/10;
# held out, eval seed 2, 40 attempts: soft and slippery ground met, strict_servo fell 12/40 against
# 4/40) in one run of 6 M frames from policy:kick: its training episodes were falling less to the
# end (term_rate/fall 0.17-0.22), and carrying its result on in a second run fell more at first.
# Evaluated with the randomisation off. Every held-out profile lies inside the draws: say so
# beside their numbers.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /randomization: tired_worn_ground
  - _self_

experiment:
  name: skills/kick_from_thesis_pd_tired_worn_ground_privileged_longer
  parent: skills/kick_from_thesis_pd_tired_worn_ground_privileged
  init_from_parent: false
  change: "kick_from_thesis_pd_tired_worn_ground_privileged in one run of 6 M frames from policy:kick"
  note: "2026-12-23, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 6.0 M frames, 33.1 min beside one training (one thread each, sim.nthread=1), seed 0, from policy:kick, its critic widened for the draws; evaluated without its randomisation. Its first 4 M frames retrace kick_from_thesis_pd_tired_worn_ground_privileged's run update for update (the same seed; term_rate/fall identical), then its training episodes fell more (0.35-0.45 from 0.17-0.22). Seed 7: 1.57 m/s, 10/10 accurate, fell 1/10; seed 1000: 1.67, 10/10, fell 3/10; leg |da| 0.114-0.127. Held out (seed 7): strict_servo 1.29 (82 %), 9/10, fell 4/10; low_friction 1.54, 10/10, fell 0/10; soft_contacts 1.54 (98 %), 9/10, fell 3/10: no steadier than at 4 M frames, and slower: not kept"
  claim: ""
  changes: [frames]
init_from: policy:kick  # kick_from_thesis_pd_steady's result
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 6_000_000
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
