# @package _global_
# Skill recipe: skills/walk_thesis_pd_symmetric_scratch (the thesis-physics walk from scratch, the
# start of policy:walk_thesis_pd's chain) learnt on randomised ground: every fine-tune of the
# finished walk kept its fast cadence (11 touchdowns a second, 0.11 s stances) and fell on soft
# ground 6-8/10, so here the gait is learnt with the soft floor already in the draws. The ground's
# ranges widen from the nominal floor over frames 1-3 M (after the first steps are learnt), a
# quarter of the resets nominal, the draws in the critic.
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
  name: skills/walk_thesis_pd_symmetric_scratch_ground
  parent: skills/walk_thesis_pd_symmetric_scratch
  init_from_parent: false
  change: "walk_thesis_pd_symmetric_scratch on randomised ground (randomization=ground, widened over frames 1-3 M, a quarter nominal, the draws in the critic)"
  note: "2026-12-24, AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 4.5 M frames, 38.4 min with its evaluation beside one training (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from scratch; evaluated without its randomisation. Seed 7: 0.693 m/s straight, 0.426 toward random goals, fell 0/10 and 0/10, walking on for the episode 0.751, fell 3/10; seed 1000: 0.686 / 0.428, fell 0 and 0, walking on 4/10; leg |da| 0.30-0.31, 0.4-0.6 % saturated; 13.2 touchdowns a second, 54 % of the steps on both feet and 40 % in flight: it hops with both feet together (a mirror-symmetric gait, which the symmetry loss allows), not the alternating walk of walk_thesis_pd_symmetric_scratch on the nominal floor (0.87-0.88 m/s). Held out (seed 7, both inside the final draws): low_friction 0.641 / 0.382 (92 % / 90 %), fell 4/10 and 0/10; soft_contacts 0.707 / 0.336 (102 % / 79 %), fell 4/10 and 2/10. Slower and no steadier on either floor: not kept"
  claim: ""
  changes: [curriculum.schedules, randomization, task.critic_observations]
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
  terminations:
    goal_reached: {time_out: true}
