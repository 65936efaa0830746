# @package _global_
# Skill recipe: kick_from_thesis_pd_tired_worn_ground's result trained on 4 M frames more (8 M in
# all) in the same draws, with the drawn physics in the critic's observation (its critic widened for
# them): does the kick learn to stay up on tired servos and soft ground given twice the frames the
# walk needed (policy:walk_sturdy: 5.5 M)? Evaluated with the randomisation off.
# Every held-out profile lies inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /randomization: tired_worn_ground
  - _self_

experiment:
  name: skills/kick_from_thesis_pd_tired_worn_ground_privileged_more
  parent: skills/kick_from_thesis_pd_tired_worn_ground
  init_from_parent: true
  change: "from kick_from_thesis_pd_tired_worn_ground's result, 4 M frames more, the drawn physics in its critic"
  note: "2026-12-23, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 4.0 M frames more (8 M from policy:kick), 23.6 min beside one training (one thread each, sim.nthread=1), seed 0, from kick_from_thesis_pd_tired_worn_ground's run (init_from=<its checkpoint.pt>), its critic widened for the draws; evaluated without its randomisation. Seed 7: 1.39 m/s, 8/10 accurate, fell 3/10; seed 1000: 1.61, 10/10, fell 2/10; leg |da| 0.125-0.129. Held out (seed 7): strict_servo 1.11 (80 %), 7/10, fell 7/10; low_friction 1.46, 8/10, fell 1/10; soft_contacts 1.46, 5/10, fell 6/10. Its training episodes fell in 30-57 % (term_rate/fall; its parent ended at 0.26-0.39): slower and no steadier than its parent; not kept"
  claim: ""
  changes: [task.critic_observations.physics, init_from]
init_from: null  # the parent's result (init_from_parent)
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
