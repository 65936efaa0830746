# @package _global_
# Skill recipe: skills/kick_from_thesis_pd_steady with the ball's speed paid only up to 1.6 m/s
# (1.8): the carried-over kick sends the ball at 1.63-1.68 m/s and falls in a third of its
# attempts; above the 1.5 m/s target a harder swing earns nothing here, so the swing that costs
# the balance is not worth having. Trained beside _steady from the same start (one change apart).
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10, leg |da| <= 0.10.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_from_thesis_pd_gentle
  parent: skills/kick_from_thesis_pd
  init_from_parent: true
  change: "from kick_from_thesis_pd's result as _steady (fall -1000, 5.5 s episodes), the ball speed paid up to 1.6 m/s (1.8)"
  note: "2 M frames, 11.2 min beside one or two trainings (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from kick_from_thesis_pd's run (init_from=its checkpoint): eval seed 1000 1.18 m/s, 8/10 accurate, fell 0/10, within 5 s 0/10; seed 7 1.32, 10/10, 0/10, 0/10 (_steady, the same start with the speed paid up to 1.8: 1.55-1.58, 10/10, 0-1/10): the cap took a fifth of the speed, under the 1.5 target, for no fall fewer; not kept"
  claim: ""
  changes: [init_from, task.rewards.fall.weight, task.episode_length_s, task.rewards.win.episode_length_s, frames, task.rewards.ball_velocity_forward.max_speed]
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
    ball_velocity_forward: {weight: 3.0, min_speed: 0.0, max_speed: 1.6}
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
