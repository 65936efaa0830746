# @package _global_
# Skill recipe: the kick in the default servos, trained on whole attempts. A training episode
# lasts 3 s and neither reaching the goal area nor walking 0.5 m from the start ends it
# (bezlab-eval's attempt runs 2 s past the first ball movement and ignores both), so falling
# after the kick costs what falling before it does: it ends the episode and with it the rolling
# ball's reward. The ball's speed toward the goal is not allowed below 0: the thesis's
# unit(goal - ball) flips sign once the ball rolls past the goal, and without the ball-in-goal
# termination falling at that moment paid more than standing (v2 and v3 fell in every attempt,
# ~0.8 s in, as the ball crossed the goal; v4 measured the speed along the start-goal line
# instead and fell 2/10, but no longer aimed: 0/10 accurate). Walking toward the ball pays only
# until the ball has moved 5 cm (no chasing it after the kick). The thesis's curriculum in one run: first kick hard (the ball's speed
# toward the goal pays 3x, a small alive bonus), then from 1.2 M frames stand still after the
# kick (after-kick penalties switched on), then from 2.4 M frames make a fall cost more than the
# kick earns (fall -10 -> -200).
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10 with the 2 s follow-through.
defaults:
  - override /task: kick
  - _self_

experiment:
  name: skills/kick
  parent: null
  init_from_parent: false
  change: "kick on whole attempts: 3 s episodes, no ball-in-goal or too-far termination, no reward for chasing the ball; kick hard, then after-kick penalties"
  note: "v4 (ball speed along the start-goal line, 5 M frames, 59 min beside a sweep): 0.84 m/s, 0/10 accurate (19 deg off), fell 2/10; v3 (no chasing, ball speed toward the goal from where the ball is, 5 M frames): 1.64 m/s, 10/10 accurate, fell 10/10 at 0.76 s; v2 (chasing rewarded, too_far ends training episodes, 6 M frames): 1.93 m/s, 10/10 accurate, fell 10/10 at 0.8 s; v1 (alive 0.5, after-kick penalties from the start, 4 M frames): 0.31 m/s, 0/10 accurate, fell 0/10; v2 at 4 M frames (two stages): 1.98 m/s, 10/10 accurate, fell 10/10 at 0.66 s"
  claim: ""
  changes: []
frames: 4_000_000
task:
  episode_length_s: 3.0
  rewards:
    velocity_to_ball: {weight: 1.0, max_speed: 0.5, until_kicked: 0.05}
    ball_velocity_forward: {weight: 3.0, min_speed: 0.0}
    win: {weight: 0.2, bonus: 100.0, time_scaled: false}
    velocity_after_kick: {weight: 0.0, distance: 0.1}
    height_after_kick: {weight: 0.0, target: 0.32, distance: 0.1}
    alive: {weight: 0.1}
    upright: {weight: 0.2}
    fall: {weight: -10.0}
    action_rate: {weight: -0.01}
  terminations:
    ball_in_goal: null
    too_far: null
curriculum:
  stages:
    - {name: kick_hard, set: {}}
    - name: follow_through
      when: {frames: 1_200_000}
      set: {task.rewards.velocity_after_kick.weight: -0.5, task.rewards.height_after_kick.weight: -5.0,
            task.rewards.alive.weight: 0.3}
    - name: no_falls
      when: {frames: 2_400_000}
      set: {task.rewards.fall.weight: -200.0}
  schedules: []
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
