# @package _global_
# Skill recipe: skills/walk_thesis_pd_symmetric_scratch_ground (the thesis-physics walk learnt
# from scratch on the widening ground) paid for fewer, longer steps from the first frame
# (feet_air_time: each landing pays its foot's air time minus 0.15 s, x 30). The same term on the
# finished walk (walk_thesis_pd_symmetric_ground_privileged_anneal_nominal_gradual_cadence, 2.5 M
# frames) left its cadence at 11 touchdowns a second and its soft-ground falls at 8/10: the gait is
# set in the first stage, so here the term is there while it is learnt. A stance longer than the
# soft floor's ~0.23 s settling time is what policy:walk_sturdy has and the thesis walk lacks.
# physics=low_friction and soft_contacts lie inside the final draws: say so beside their numbers.
# Target (issue 12): held out >= 80 % of every speed and at most one extra fall in 10, the
# training-physics walk >= 1.0 / 0.55 m/s.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /curriculum: walk_mixed_goal
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_scratch_ground_cadence
  parent: skills/walk_thesis_pd_symmetric_scratch_ground
  init_from_parent: false
  change: "walk_thesis_pd_symmetric_scratch_ground with fewer, longer steps paid from the first frame (feet_air_time weight 30, threshold 0.15 s)"
  note: "2026-12-24, AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 4.5 M frames, 39.0 min with its evaluation beside one or two trainings (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from scratch; evaluated without its randomisation. Seed 7: 0.427 m/s straight, 0.285 toward random goals, fell 0/10 and 0/10, walking on 0.443, fell 0/10; seed 1000: 0.437 / 0.284, fell 2/10 and 0/10, walking on 2/10; leg |da| 0.37-0.38, 0.0-0.2 % saturated; 1.3-1.6 touchdowns a second, 96-97 % of the steps on both feet: it slides its feet instead of lifting them, a landing being what the term charges (at 2.7 M frames already 99 % on both feet). Held out (seed 7, both inside the final draws): low_friction 0.437 / 0.259 (102 % / 91 %), fell 2/10 and 0/10; soft_contacts 0.517 / 0.282 (121 % / 99 %), fell 1/10 and 1/10, walking on 7/10: the first thesis-physics walk to keep its feet on soft ground over the 2 m attempt, at 43 % of the speed target and a shuffle, not a walk; not kept"
  claim: ""
  changes: [task.rewards.feet_air_time]
curriculum:
  schedules:  # the ground's ranges widen from the nominal floor to the whole draw
    - {param: randomization.contact_time.high, start: 1.0, end: 3.0, frames: [1_000_000, 3_000_000]}
    - {param: randomization.friction.low, start: 1.0, end: 0.45, frames: [1_000_000, 3_000_000]}
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
frames: 4_500_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness, for the critic only
  rewards:
    velocity_forward: {max_speed: 1.5}
    fall: {weight: -30.0}
    feet_air_time: {weight: 30.0, threshold: 0.15}  # a landing after 0.1 s in the air costs 1.5, after 0.3 s pays 4.5
  terminations:
    goal_reached: {time_out: true}
