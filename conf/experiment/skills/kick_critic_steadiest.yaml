# @package _global_
# Skill recipe: skills/kick_critic_steadier (the privileged-critic kick with a fall costing -600:
# 100 attempts on seeds 7, 1000, 2 and 3 gave 1.52-1.54 m/s, 92/100 accurate, 11 falls, against
# the shipped kick's 1.60-1.66, 100/100, 14 falls) trained on with the fall doubled again
# (-600 -> -1200).
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_critic_steadiest
  parent: skills/kick_critic_steadier
  init_from_parent: true
  change: "from kick_critic_steadier's result: fall -600 -> -1200, 1 M frames"
  note: "1 M frames, 7.5 min beside two trainings (AMD EPYC, one thread each), from kick_critic_steadier's run: diverged: the critic's loss rose to 1e4 and its gradient norm to 1e3-5e4, which (clipped together with the actor's, algo.clip_grad=joint) scaled the actor's gradient down and then, as it fell again, let Adam take giant actor steps: KL 5-30 from 140 k frames on; eval seed 1000 1.59 m/s, 10/10, fell 6/10; not kept (skills/kick_critic_steadiest_clipped clips the two networks apart)"
  claim: ""
  changes: [task.rewards.fall.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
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
