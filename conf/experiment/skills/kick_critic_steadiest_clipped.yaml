# @package _global_
# Skill recipe: skills/kick_critic_steadiest (a fall costing -1200, from kick_critic_steadier's
# result) with the actor's and the critic's gradients clipped apart (algo.clip_grad=per_network):
# clipped together, the critic's huge loss under that penalty first scaled the actor's gradient
# to nothing and then let Adam take giant actor steps (KL 5-30): the run diverged.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_critic_steadiest_clipped
  parent: skills/kick_critic_steadier
  init_from_parent: true
  change: "from kick_critic_steadier's result: fall -600 -> -1200 (as skills/kick_critic_steadiest) with actor and critic gradients clipped apart (algo.clip_grad=per_network), 1 M frames"
  note: "1 M frames, 9 min beside two trainings (AMD EPYC, one thread each), from kick_critic_steadier's run: stable (KL 0.015-0.035, return 500-780, where kick_critic_steadiest diverged); eval seed 1000 1.30 m/s, 10/10 accurate, fell 0/10; seed 7 1.28, 10/10, fell 0/10; seed 2 (40) 1.30, 36/40, fell 3/40; leg |da| 0.19, 3.3-3.9 % saturated: 3 falls in 60, the fewest of the default-servo kicks, for a ball 20 % slower than the shipped kick's (1.5 m/s not met); not shipped"
  claim: ""
  changes: [algo.clip_grad, task.rewards.fall.weight]
init_from: null  # the parent's result (init_from_parent)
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
    fall: {weight: -1200.0}
    action_rate: {weight: -0.04}
  terminations:
    ball_in_goal: null
    too_far: null
