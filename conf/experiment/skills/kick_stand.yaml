# @package _global_
# Skill recipe: skills/kick_steady (the shipped kick's recipe) on 6 s episodes (3 s before). The
# shipped kick stands through bezlab-eval's 2 s follow-through in 86 of 100 attempts, but run on
# it falls in 17 of 40 attempts by the end of its own 3 s episode and in 40 of 40 within 5 s of
# the kick (seed 2, at 2.1-4.3 s): trained on 3 s episodes it never had to stand longer, and the
# after-kick terms (alive, upright, height, stillness, fall) pay for standing only while the
# episode lasts. bezlab-eval now reports fell_in_5s beside fell.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10, and standing 5 s after the kick.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_stand
  parent: skills/kick_steady
  init_from_parent: false
  change: "kick_steady on 6 s episodes (3 s)"
  note: "2.5 M frames, 19.6 min beside two trainings (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from policy:kick: eval seed 1000 1.66 m/s, 8/10 accurate, fell 6/10, fell within 5 s of the kick 6/10; seed 7 1.70, 9/10, fell 7/10, within 5 s 9/10 (policy:kick, seed 7: 1.66, 10/10, 4/10, within 5 s 10/10); leg |da| 0.14: trained to stand 6 s, it falls sooner, within the 2 s; not kept"
  claim: ""
  changes: [init_from, task.episode_length_s, task.rewards.win.episode_length_s, frames]  # win reads the episode length (unused: time_scaled false)
init_from: policy:kick_steady  # the kick shipped as policy:kick 2026-12-15 to 2026-12-21
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 2_500_000
task:
  episode_length_s: 6.0
  rewards:
    velocity_to_ball: {weight: 1.0, max_speed: 0.5, until_kicked: 0.05}
    ball_velocity_forward: {weight: 3.0, min_speed: 0.0, max_speed: 1.8}
    win: {weight: 0.2, bonus: 100.0, time_scaled: false}
    velocity_after_kick: {weight: -0.5, distance: 0.1}
    height_after_kick: {weight: -5.0, target: 0.32, distance: 0.1}
    alive: {weight: 0.3}
    upright: {weight: 0.2}
    fall: {weight: -300.0}
    action_rate: {weight: -0.01}
  terminations:
    ball_in_goal: null
    too_far: null
