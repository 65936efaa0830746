# @package _global_
# Skill recipe: kick_from_thesis_pd_tired_worn_ground_privileged (policy:kick on tired, worn servos
# and soft, slippery ground, the draws in its critic: 1.79 m/s, 10/10, fell 2/10; tired servos fell
# it 12/40 against 4/40) with the ball's speed paid only up to 1.6 m/s: the kick is over 0.08 s
# into the attempt, before the robot can feel how tired its servos are, so one kick has to suit
# every draw; a softer one leaves the tired servos more to recover with.
# Evaluated with the randomisation off. Every held-out profile lies inside the draws: say so
# beside their numbers.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /randomization: tired_worn_ground
  - _self_

experiment:
  name: skills/kick_from_thesis_pd_tired_worn_ground_privileged_capped
  parent: skills/kick_from_thesis_pd_tired_worn_ground_privileged
  init_from_parent: false
  change: "kick_from_thesis_pd_tired_worn_ground_privileged with the ball's speed paid up to 1.6 m/s (from 1.8)"
  note: "2026-12-23, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 4.0 M frames, 20.9 min (beside one training for its first 15 min, one thread each, sim.nthread=1), seed 0, from policy:kick, its critic widened for the draws; evaluated without its randomisation. Seed 7: 1.15 m/s, 0/10 accurate, fell 2/10; seed 1000: 1.24, 0/10, fell 2/10; leg |da| 0.047. Held out (seed 7): strict_servo 1.04, 0/10, fell 0/10; low_friction 1.19, 0/10, fell 7/10; soft_contacts 1.03, 3/10, fell 3/10. Its training episodes fell as often as its parent's (term_rate/fall 0.18-0.23 over the last half), but with the ball paid up to 1.6 m/s the kick gave up its speed and its aim altogether: not kept"
  claim: ""
  changes: [task.rewards.ball_velocity_forward.max_speed]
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
    physics: {}  # the episode's drawn factors; the critic widened for them, at zero weight
  rewards:
    velocity_to_ball: {weight: 1.0, max_speed: 0.5, until_kicked: 0.05}
    ball_velocity_forward: {weight: 3.0, min_speed: 0.0, max_speed: 1.6}  # 1.8 in the parent: a softer kick, margin for tired servos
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
