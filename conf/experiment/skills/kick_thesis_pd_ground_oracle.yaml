# @package _global_
# Diagnostic, not a deployable kick: kick_thesis_pd_ground_privileged_anneal_nominal_gradual with
# the episode's drawn ground (friction, contact time) in the policy's observation as well as the
# critic's. The robot cannot measure either; the question is whether a kick that knows the floor
# holds soft ground in thesis physics at all (then an estimate from the joints is the way), or
# falls there whatever it knows (then the kick itself must change).
# Evaluate it with its randomisation on and the draw pinned to the profile, e.g. soft ground:
#   bezlab-eval checkpoint=<run>/checkpoint.pt randomization.nominal_share=0
#     randomization.contact_time.low=2.5 randomization.contact_time.high=2.5
#     randomization.friction.low=1 randomization.friction.high=1
# (a 2.5x draw is physics=soft_contacts: tests/test_randomization.py).
defaults:
  - override /task: kick
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/kick_thesis_pd_ground_oracle
  parent: skills/kick_thesis_pd_ground_privileged_anneal_nominal_gradual
  init_from_parent: false
  change: "kick_thesis_pd_ground_privileged_anneal_nominal_gradual with the drawn ground in the policy's observation too (task.observations.physics: an oracle, not a deployable kick)"
  note: "2026-12-24, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 3.0 M frames, 31.2 min beside one training (seeds 0 and 1 side by side; one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), from policy:kick_thesis_pd, its actor widened for the draws at zero weight, a fresh critic with them. Evaluated with the draw pinned (10 attempts; nominal: randomization.nominal_share=1; slippery: friction 0.5x on every geom, contact time 1x; soft: contact time 2.5x, friction 1x, the soft_contacts profile). Training seed 1: seed 7 2.23 m/s, 10/10 accurate, fell 1/10 (seed 1000: 2.07, 10/10, fell 0/10); slippery 1.88 (85 %), 10/10, fell 1/10; soft 1.92 (86 %), 7/10, fell 1/10 (within 5 s 5/10); leg |da| 0.07-0.09. Training seed 0: seed 7 2.03, 10/10, fell 7/10 (1000: 2.01, 9/10, fell 7/10); slippery 1.84, 10/10, fell 7/10; soft 1.85, 8/10, fell 3/10; its training episodes' falls rose from 35-38 % to 65 % over the last 300 k frames. Training seed 1 on a fresh evaluation seed, 5, 40 attempts: nominal 2.22, 40/40, fell 3/40; soft 2.01 (91 %), 37/40, fell 9/40 (within 5 s 15/40): six extra falls in 40, over the target's one in 10 (kick_thesis_pd_ground_privileged_anneal_nominal_gradual, the same without the floor observed, on the same 40: nominal 2.04, 39/40, fell 1/40; soft_contacts 1.85, 30/40, fell 17/40). The kick that knows the floor fell 1/10 and 9/40 on soft ground from one training seed of two (every kick that does not: 6-8/10), the other lost its footing everywhere: much of the soft-ground falls is what the policy cannot see, not all, so an estimate of the floor from the joints' history is the next thing to try; not a deployable kick (the robot cannot measure either factor)"
  claim: ""
  changes: [task.observations.physics, eval.episodes]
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
eval:
  episodes: 0  # the run's own evaluation turns the draws off, which the policy reads: evaluate as above
task:
  episode_length_s: 4.0
  observations:
    physics: {}  # the oracle: the episode's drawn friction and softness, appended at zero weight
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
