# @package _global_
# Skill recipe: skills/kick_critic_smooth (from kick_steady_critic's result, action rate -0.04:
# 1.52-1.57 m/s, 58/60 accurate, 6/60 falls) with the actor's and the critic's gradients clipped
# apart (algo.clip_grad=per_network), the one change: does clipping per network, which kept the
# -1200 fall from diverging (skills/kick_critic_steadiest_clipped), cost or help a recipe that
# trained well clipped jointly? Start it from a run of skills/kick_steady_critic:
#   bezlab-train +experiment/skills=kick_critic_smooth_clipped init_from=<that run>
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_critic_smooth_clipped
  parent: skills/kick_critic_smooth
  init_from_parent: false
  change: "kick_critic_smooth with actor and critic gradients clipped apart (algo.clip_grad=per_network)"
  note: "1 M frames, 6.4 min beside one training (AMD EPYC, one thread each), from kick_steady_critic's run (the one kick_critic_smooth started from this session): eval seed 1000 1.33 m/s, 9/10 accurate, fell 2/10; seed 7 1.32, 8/10, fell 3/10; leg |da| 0.18 (kick_critic_smooth, clipped jointly: 1.57, 10/10, 1/10 and 1.52, 9/10, 2/10): clipping per network made this recipe slower and less accurate, so it stays an option for huge penalties and joint stays the default; not kept"
  claim: ""
  changes: [algo.clip_grad]
init_from: null  # a run of skills/kick_steady_critic, on the command line
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
  clip_grad: per_network
frames: 1_000_000
task:
  episode_length_s: 4.0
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
    fall: {weight: -300.0}
    action_rate: {weight: -0.04}
  terminations:
    ball_in_goal: null
    too_far: null
