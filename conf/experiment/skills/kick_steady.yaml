# @package _global_
# Skill recipe: the shipped kick (policy:kick, made by +experiment/skills=kick) trained on to stay
# up through the 2 s follow-through: its actor and normaliser, a fresh critic fitted alone first,
# the kick recipe's last-stage rewards from the first frame (after-kick penalties on), a fall
# costing more (-200 -> -300) and the ball's speed paid only up to 1.8 m/s: above the 1.5 m/s
# target a harder swing earns nothing, so it is not worth the fall it risks.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10, and held-out physics keeping
# >= 80 % of the speed with at most one extra fall.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick_steady
  parent: skills/kick
  init_from_parent: true  # it was run from policy:kick of 2026-12-15, skills/kick's result
  change: "from the shipped kick: follow-through penalties from the start, fall -300, ball speed paid up to 1.8 m/s"
  note: "v2 (this file, 1.5 M frames, 17.7 min beside one to three other trainings; shipped as policy:kick): eval seed 1000 1.60 m/s, 10/10 accurate, fell 0/10; seed 7 1.66, 10/10, fell 4/10; seeds 2 and 3 (40 attempts each) 1.60 / 1.59 m/s, 40/40 and 40/40 accurate, fell 4/40 and 6/40. Run a second time, from its own result (1.5 M frames, 7.6 min): seed 1000 1.69 m/s, 9/10, fell 3/10; seeds 2 and 3: 30/40 and 30/40 accurate, fell 9/40 and 17/40: worse, not kept. v1 (fall -200, randomization=robust, ball speed uncapped, 2 M frames, 25.5 min beside three trainings): 1.46 m/s, 3/10 accurate, fell 10/10 (eval seed 1000)"
  claim: ""
  changes: [algo.critic_warmup, curriculum.stages, frames, task.rewards]
init_from: null  # the parent's result (init_from_parent); shipped as policy:kick_steady
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 1_500_000
task:
  episode_length_s: 3.0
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
