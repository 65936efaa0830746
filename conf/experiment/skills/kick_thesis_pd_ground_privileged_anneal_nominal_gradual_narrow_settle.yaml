# @package _global_
# Skill recipe: kick_thesis_pd_ground_privileged_anneal_nominal_gradual_narrow (over three
# training seeds slippery ground fells it 2-3/10 and soft ground 2-4/10 in the 2 s attempt, 6/10
# within 5 s) pulled back toward the ready pose once the ball is 0.5 m on its way
# (posture_after_kick -0.2, the L2 distance of the joints from the ready pose): Bez in the thesis
# physics stands 5 s at zero action on the soft floor, so the ready pose is a stance that holds
# there, and the falls come after the kick. The pull starts late (about 0.25 s after contact at
# 2 m/s) because in the default servos pulling back at 0.1 m (kick_settle, -0.5) felled the kick.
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
  name: skills/kick_thesis_pd_ground_privileged_anneal_nominal_gradual_narrow_settle
  parent: skills/kick_thesis_pd_ground_privileged_anneal_nominal_gradual_narrow
  init_from_parent: false
  change: "kick_thesis_pd_ground_privileged_anneal_nominal_gradual_narrow pulled toward the ready pose once the ball is 0.5 m on its way (posture_after_kick -0.2)"
  note: "2026-12-24, AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 3.0 M frames, 21.4 min with its evaluation beside one training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from policy:kick_thesis_pd under a fresh critic with the draws, its std reset to 0.12; evaluated without its randomisation. Seed 7: 2.39 m/s, 10/10 accurate, fell 0/10 (within 5 s 0/10); seed 1000: 2.29, 10/10, fell 0/10 (within 5 s 1/10); leg |da| 0.065-0.068, 9.6-10.2 % saturated. Held out (seed 7, both inside the final draws): low_friction 1.88 (78 %), 10/10, fell 3/10; soft_contacts 2.19 (91 %), 4/10, fell 5/10 (within 5 s 6/10); the parent from the same seed: 2 and 4 falls. The fastest thesis kick on the nominal floor, no steadier held out: not kept"
  claim: ""
  changes: [task.rewards.posture_after_kick]
curriculum:
  schedules:  # the ground's ranges widen from the nominal floor to the whole draw
    - {param: randomization.contact_time.high, start: 1.0, end: 3.0, frames: [0, 2_000_000]}
    - {param: randomization.friction.low, start: 1.0, end: 0.45, frames: [0, 2_000_000]}
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
init_from: policy:kick_thesis_pd  # the parent's start
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  init_from_std: 0.12  # policy:kick_thesis_pd saved 0.23: explore less, fall less from the noise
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
    posture_after_kick: {weight: -0.2, distance: 0.5}  # joints' L2 distance from the ready pose, the ball 0.5 m gone
  terminations:
    ball_in_goal: null
    too_far: null
