# @package _global_
# Skill recipe: kick_thesis_pd_ground_privileged_anneal_nominal (the thesis-physics kick fine-tuned
# on randomised ground from its first update: its training episodes fell 70 % of the time for the
# first two million frames, and soft_contacts fell it 8/10) with the ground's ranges widened
# gradually: the softest and the most slippery floor reach the draws over the first 2 M frames
# (curriculum.schedules on randomization.<entry>.<bound>), the last 1 M on the whole range.
# physics=low_friction and soft_contacts lie inside the final draws: say so beside their numbers.
# Target (issue 12): >= 1.3 m/s, >= 9/10 accurate, fell <= 2/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/kick_thesis_pd_ground_privileged_anneal_nominal_gradual
  parent: skills/kick_thesis_pd_ground_privileged_anneal_nominal
  init_from_parent: false
  change: "kick_thesis_pd_ground_privileged_anneal_nominal with the ground's ranges widened over the first 2 M frames (curriculum.schedules: contact time's high end 1 -> 3x, friction's low end 1 -> 0.45x)"
  note: "2026-12-24, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 3.0 M frames, 34.0 min beside one training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from policy:kick_thesis_pd under a fresh critic with the draws; evaluated without its randomisation (the run's own evaluation stopped on the schedule, mended in bezlab-eval the same day). Seed 7: 2.10 m/s, 10/10 accurate, fell 0/10 (within 5 s 0/10); seed 1000: 1.96, 10/10, fell 1/10; leg |da| 0.053-0.059, 14-15 % saturated. Held out (seed 7, both inside the final draws): low_friction 1.65 (79 %), 9/10, fell 3/10; soft_contacts 1.85 (88 %), 8/10, fell 6/10 (within 5 s 8/10). The training episodes fell 54-60 % of the time on the narrow ranges at first, 29-38 % on the whole range at the end (_anneal_nominal: 43-55 %): the widening kept the speed (2.10 m/s against 1.73) and took two soft-ground falls off, slippery ground two falls worse; neither held: not kept. Seed 5, 40 attempts: 2.04, 39/40, fell 1/40; soft_contacts 1.85 (91 %), 30/40, fell 17/40 (kick_thesis_pd_ground_oracle, seed 1: 9/40)"
  claim: ""
  changes: [curriculum.schedules]
curriculum:
  schedules:  # the ground's ranges widen from the nominal floor to the whole draw
    - {param: randomization.contact_time.high, start: 1.0, end: 3.0, frames: [0, 2_000_000]}
    - {param: randomization.friction.low, start: 1.0, end: 0.45, frames: [0, 2_000_000]}
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
init_from: policy:kick_thesis_pd  # the parent's start
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  lr_max: 3.0e-4  # the adaptive rate never above its start: a fine-tune moves by small steps
  lr_schedule: linear  # that ceiling falls to lr_min (1e-5) by the last frame
  critic_warmup: 10  # a fresh critic learns the policy's values before the policy moves
frames: 3_000_000
task:
  episode_length_s: 4.0
  critic_observations:
    lin_vel: {}
    foot_contacts: {}
    physics: {}  # the episode's drawn ground; the critic widened for it, at zero weight
  rewards:
    velocity_to_ball: {weight: 1.0, max_speed: 0.5, until_kicked: 0.05}
    ball_velocity_forward: {weight: 3.0, min_speed: 0.0, max_speed: 1.5}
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
