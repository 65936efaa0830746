# @package _global_
# Diagnostic: the thesis-physics kick that settles after the ball (0 falls in 20 nominal, 3 slippery
# and 5 soft in 10) on the walk's two floors instead of the widening drawn ground: half the resets
# the nominal floor, half 2.5x contact time (physics=soft_contacts), friction nominal. The two-floor
# walks kept their held-out 2 m attempts on soft ground; does the kick? low_friction lies outside.
defaults:
  - override /task: kick
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/kick_thesis_pd_ground_privileged_anneal_nominal_gradual_narrow_settle_two_floors
  parent: skills/kick_thesis_pd_ground_privileged_anneal_nominal_gradual_narrow_settle
  init_from_parent: false
  change: "kick_thesis_pd_ground_privileged_anneal_nominal_gradual_narrow_settle on two floors (half nominal, half 2.5x contact time, friction nominal) instead of the widening drawn ground; algo.loc_bound null -> 5 (the default since 2026-12-24; its parent trained unbounded)"
  note: "2026-12-25 (nineteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 3.0 M frames, 33.9 min with its evaluation beside one training, the CI suite and evaluations (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from policy:kick_thesis_pd under a fresh critic, its std reset to 0.12; evaluated without its randomisation. Seed 7: 2.22 m/s, 10/10 accurate, fell 2/10 (within 5 s 2/10); seed 1000: 2.22, 10/10, fell 0/10 (within 5 s 1/10); leg |da| 0.071, 9.8 % saturated. Held out (seed 7): soft_contacts (a training floor) 2.16 (97 %), 10/10, fell 4/10 (two extra; within 5 s 7/10); low_friction (outside the draws) 1.83 (82 %), 9/10, fell 8/10. The parent on the widening drawn ground: 0 nominal falls, soft 5/10, slippery 3/10. Trained on the soft floor itself the kick still falls there, and the slippery floor it never saw fells it: the walk's two floors do not carry over to the kick. Not kept"
  claim: ""
  changes: [curriculum.schedules, randomization.nominal_share, randomization.friction, randomization.contact_time, algo.loc_bound]
curriculum:
  schedules: []  # the two floors from the first frame, no widening
randomization:
  nominal_share: 0.5  # half the resets keep the nominal floor
  friction: {low: 1.0, high: 1.0}  # the nominal floor friction
  contact_time: {low: 2.5, high: 2.5}  # the other half: 50 ms contacts (physics=soft_contacts)
init_from: policy:kick_thesis_pd  # the parent's start
algo:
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
