# @package _global_
# Skill recipe: the thesis-physics kick (policy:kick_thesis_pd, which stands 5 s after its kick in
# 10/10 attempts) carried over to the default servos. Run unchanged on robot=bez sim=default it
# already kicks 1.54 m/s, 6/10 accurate, and falls 5/10, but those that stay up 2 s stay up 5 s
# (fell_in_5s 5/10, seed 7), where policy:kick, trained in these servos, falls within 5 s in
# every attempt. So this starts from the kick that knows how to stand and teaches it these servos:
# its actor and normaliser, a fresh privileged critic fitted alone first, the smoother recipe's
# rewards with the ball's speed paid up to 1.8 m/s (the target here is 1.5, not 1.3).
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10, leg |da| <= 0.10.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_from_thesis_pd
  parent: skills/kick_thesis_pd_smoother
  init_from_parent: false
  change: "policy:kick_thesis_pd trained on in the default servos (robot=bez sim=default), ball speed paid up to 1.8 m/s"
  note: "1.5 M frames, 10.2 min beside one training (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from policy:kick_thesis_pd (its actor and normaliser, a fresh critic): eval seed 1000 1.68 m/s, 8/10 accurate, fell 2/10, fell within 5 s of the kick 3/10; seed 7 1.67, 8/10, fell 3/10, within 5 s 3/10; seed 2 (40) 1.63, 34/40, fell 13/40, within 5 s 14/40; leg |da| 0.04: a third fall, but the rest stand 5 s (policy:kick: 40/40 fall within 5 s); trained on as _steady"
  claim: ""
  changes: [robot, sim, init_from, frames, task.rewards.ball_velocity_forward.max_speed]
init_from: policy:kick_thesis_pd
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 1_500_000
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
    fall: {weight: -600.0}
    action_rate: {weight: -0.4}
  terminations:
    ball_in_goal: null
    too_far: null
