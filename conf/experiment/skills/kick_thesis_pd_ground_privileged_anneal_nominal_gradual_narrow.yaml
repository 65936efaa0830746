# @package _global_
# Skill recipe: kick_thesis_pd_ground_privileged_anneal_nominal_gradual (soft_contacts still
# fell it 6/10) exploring with a narrower policy std (0.23 -> 0.12, as the thesis walk's
# _narrow stage): its training episodes fell 54-60 % of the time on the nominal floor at
# first, where the deterministic kick falls 0/10, so the floor's falls were lost in the
# exploration's; with less noise a training fall is mostly the floor's.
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
  name: skills/kick_thesis_pd_ground_privileged_anneal_nominal_gradual_narrow
  parent: skills/kick_thesis_pd_ground_privileged_anneal_nominal_gradual
  init_from_parent: false
  change: "kick_thesis_pd_ground_privileged_anneal_nominal_gradual exploring with the policy's std reset to 0.12 (algo.init_from_std)"
  note: "2026-12-24, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 3.0 M frames, 34.6 min beside one training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from policy:kick_thesis_pd under a fresh critic with the draws, its std reset to 0.12; evaluated without its randomisation. Seed 7: 2.03 m/s, 10/10 accurate, fell 0/10 (within 5 s 0/10); seed 1000: 2.07, 10/10, fell 0/10 (within 5 s 2/10); leg |da| 0.076-0.078, 9.7-9.9 % saturated. Held out (seed 7, both inside the final draws): low_friction 1.68 (83 %), 10/10, fell 2/10; soft_contacts 1.78 (87 %), 9/10, fell 4/10 (_gradual: 3 and 6). Seed 1000: low_friction 1.70 (82 %), 10/10, fell 0/10; soft_contacts 1.81 (87 %), 9/10, fell 3/10. Seed 5, 40 attempts: 2.21, 40/40, fell 0/40; low_friction 1.69 (76 %), 37/40, fell 12/40; soft_contacts 1.86 (84 %), 34/40, fell 11/40 (_gradual 17/40, the oracle 9/40). Training seed 1 (36.5 min beside the test suite, one thread): seed 7 1.84 m/s, 7/10 accurate, fell 1/10; seed 1000 1.82, 8/10, fell 2/10 (within 5 s 3/10); low_friction 1.51 (82 %), 9/10, fell 3/10; soft_contacts 1.62 (88 %), 2/10, fell 3/10 (within 5 s 5/10): neither its aim nor its held-out falls reproduce. Training seed 2 (2026-12-24, AMD EPYC family 26 model 2, Zen 5, 22.3 min beside one training, one thread each): seed 7 2.12 m/s, 10/10, fell 0/10; seed 1000 2.03, 10/10, fell 1/10; low_friction 1.74 (82 %), 9/10, fell 3/10 (within 5 s 4/10); soft_contacts 1.97 (93 %), 10/10, fell 2/10 (within 5 s 6/10). Over three training seeds slippery ground fells it 2-3/10 and soft ground 2-4/10 in the 2 s attempt (6/10 within 5 s on soft ground for seed 2), the held-out target missed by every seed. Training seed 3 (the same day and machine) diverged: from 0.53 M frames the update's KL stayed at 0.3-0.9 with the learning rate already at its 1e-5 floor and the policy's std unchanged (0.120), pre-clip gradient norms 1e3-1e4, the return falling from about 130 to -440, then a non-finite gradient norm at 0.74 M frames, where the run stopped itself with its last checkpoint (resumed, it stopped again two iterations on; resumed with algo.update_precision=float32 it went on at KL about 90). A KL that size at the floor rate does not come from the step size; the observation normaliser's statistics moving between batches is one candidate, not yet examined. Its training episodes still fell 24-69 % of the time (_gradual: 29-60 %): most training falls are the floor's, not the noise's; the best thesis kick on held-out ground so far, still two and four falls; not kept Training seed 3 again with algo.loc_bound=5 (2026-12-24, the same machine, 17.0 min beside one or two trainings; unbounded it had died at 0.74 M frames with arm and hip means at |loc| 9-29): finished, 1 update in 733 with a KL over 0.1 (44 in 182 unbounded), |loc| at most 4.5; seed 7 2.01 m/s, 10/10, fell 2/10; seed 1000 2.06, 10/10, fell 4/10; low_friction 1.77 (88 %), 10/10, fell 4/10; soft_contacts 1.82 (91 %), 9/10, fell 3/10: the held-out target missed as by seeds 0-2"
  claim: ""
  changes: [algo.init_from_std]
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
  terminations:
    ball_in_goal: null
    too_far: null
