# @package _global_
# Skill recipe: skills/walk_thesis_pd_symmetric_scratch_ground (the thesis-physics walk learnt
# from scratch on the widening ground) charged for every control step with both feet off the
# floor (airborne, -4 a step, twice the velocity reward at 1 m/s). Learnt on the drawn ground it hopped
# on both feet together (40 % of its steps in flight, 13 touchdowns a second) and fell 4/10 on soft
# and slippery ground; paid for long steps instead (_cadence) it slid its feet (0.43 m/s) and kept
# them on soft ground. Here the hop costs and a landing does not, so the feet may step at any
# cadence as long as one of them is down.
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
  name: skills/walk_thesis_pd_symmetric_scratch_ground_grounded
  parent: skills/walk_thesis_pd_symmetric_scratch_ground
  init_from_parent: false
  change: "walk_thesis_pd_symmetric_scratch_ground with the flight phases charged from the first frame (airborne weight -4)"
  note: ""
  claim: ""
  changes: [task.rewards.airborne]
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
    airborne: {weight: -4.0}  # both feet off the floor, per control step
  terminations:
    goal_reached: {time_out: true}
