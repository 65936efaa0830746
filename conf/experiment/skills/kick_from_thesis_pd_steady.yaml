# @package _global_
# Skill recipe: skills/kick_from_thesis_pd (the thesis-physics kick trained on in the default
# servos: 1.63-1.68 m/s, 34/40 and 8/10 accurate, fell 13/40 and 3/10, but those that stand 2 s
# stand 5 s, where policy:kick falls within 5 s every time) trained on to fall less: a fall
# costs -1000 (-600), and episodes last 5.5 s (4 s), so standing is paid until 5 s past the kick.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10, leg |da| <= 0.10.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_from_thesis_pd_steady
  parent: skills/kick_from_thesis_pd
  init_from_parent: true
  change: "from kick_from_thesis_pd's result: fall -600 -> -1000, 5.5 s episodes (4 s), 2 M frames"
  note: "2 M frames, 12.0 min beside one or two trainings (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from kick_from_thesis_pd's run (init_from=its checkpoint): eval seed 1000 1.58 m/s, 10/10 accurate, fell 0/10, fell within 5 s of the kick 0/10; seed 7 1.55, 10/10, 1/10, 1/10; seeds 2 and 3 (40 each) 1.59 / 1.60, 38/40 and 38/40, fell 2/40 and 1/40, the same within 5 s; leg |da| 0.086-0.089, 2 % saturated: 4 falls in 100 attempts, each robot that stands through the 2 s stands 5 s. Held out (seed 7): strict_servo 1.37 m/s (88 %), 9/10, fell 3/10; low_friction 1.61 (104 %), 9/10, fell 1/10; soft_contacts 1.40 (90 %), 3/10, fell 9/10. Shipped as policy:kick (2026-12-21). Trained again with seed=1, the chain from policy:kick_thesis_pd (`-m ... seed=1`, 10.1 + 10.2 min beside one training): its first stage drifted to a harder kick that falls (eval seed 1000 1.93 m/s, 4/10 accurate, fell 9/10), and this stage from there fell in every training episode (return -650, KL up to 1.6): 1.85 m/s, 4/10, fell 10/10. This stage alone, from the seed-0 first stage (the start that made policy:kick), with seed=1 (9.6 min): eval seed 1000 1.65 m/s, 6/10, fell 6/10; seed 7 1.65, 9/10, fell 3/10; trained on once more from there (9.6 min): seed 1000 1.31, 3/10, fell 3/10; with seed=2 (10.2 min): seed 1000 1.49, 8/10, fell 9/10; seed 7 1.47, 6/10, fell 9/10 (10/10 within 5 s). The shipped result came from one training seed of three from the same start: the recipe does not reproduce it. The two stages again from policy:kick_thesis_pd with seed=3 (-m +experiment/skills=kick_from_thesis_pd_steady seed=3, 2026-12-22, AMD EPYC, alone on both cores): 3.5 M frames, 10.5 min wall-clock with the evaluations (training 4.4 + 5.9 min, ~5.4 k frames/s); eval seed 7 1.81 m/s, 10/10 accurate, fell 2/10; seed 1000 1.81, 10/10, fell 0/10; seed 2 (40) 1.78, 39/40, fell 4/40; leg |da| 0.069-0.078, 7.6-8.3 % saturated: faster than the shipped kick, the falls on the 1/10 line (6 in 60)"
  claim: ""
  changes: [init_from, task.rewards.fall.weight, task.episode_length_s, task.rewards.win.episode_length_s, frames]  # win reads the episode length (unused: time_scaled false)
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
