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
  note: ""
  claim: ""
  changes: [curriculum.schedules, randomization, task.critic_observations]
curriculum:
  schedules:  # the ground's ranges widen from the nominal floor to the whole draw
    - {param: randomization.contact_time.high, start: 1.0, end: 3.0, frames: [1_000_000, 3_000_000]}
    - {param: randomization.friction.low, start: 1.0, end: 0.45, frames: [1_000_000, 3_000_000]}
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
algo:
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
