# @package _global_
# Skill recipe: skills/walk_thesis_pd_symmetric_scratch_ground_grounded (the thesis-physics walk
# learnt from scratch on the widening ground, charged for flight: an alternating walk with 0.4 % of
# its steps in flight, no straight fall on soft or slippery ground in 10, but 0.74 m/s) trained on
# with walk_thesis_pd_symmetric_fast's change, the one that sped up policy:walk_thesis_pd's chain:
# the forward-velocity reward doubled and half the goals random. The ground stays drawn over its
# whole range (no widening: the parent ended on it).
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_scratch_ground_grounded_fast
  parent: skills/walk_thesis_pd_symmetric_scratch_ground_grounded
  init_from_parent: true
  change: "from walk_thesis_pd_symmetric_scratch_ground_grounded's result (its critic included): velocity_forward weight 2 -> 4, half random goals, the whole ground drawn from the start, 2 M frames"
  note: "2026-12-24, AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 11.7 min with its evaluation beside two trainings (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from the parent's seed-0 run (init_from=its checkpoint). Seed 7: 0.731 m/s straight, 0.400 toward random goals, fell 0/10 and 0/10, walking on 0.929, fell 3/10; seed 1000: 0.730 / 0.410, fell 0 and 1; leg |da| 0.42, 2.3 % saturated; 15.2 touchdowns a second, 38 % of the steps on both feet, 0.2 % in flight. Held out (seed 7, both inside the draws): low_friction 0.685 / 0.316 (94 % / 79 %), fell 0 and 1; soft_contacts 0.815 / 0.409 (111 % / 102 %), fell 0 and 0 (walking on for the episode 10/10). Faster toward random goals (0.35 -> 0.40), not straight (0.74 -> 0.73): the doubled velocity reward that took policy:walk_thesis_pd's chain from 0.88 to 0.93 m/s did not lengthen this walk's steps; held out within one point of the target (slippery random goals 79 %)"
  claim: ""
  changes: [curriculum.schedules, curriculum.stages, frames, task.params.goal_mode, task.rewards.velocity_forward.weight]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
frames: 2_000_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness, for the critic only
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -30.0}
    airborne: {weight: -4.0}  # both feet off the floor, per control step
  terminations:
    goal_reached: {time_out: true}
