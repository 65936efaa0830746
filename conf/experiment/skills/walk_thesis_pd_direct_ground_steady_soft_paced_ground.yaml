# @package _global_
# Skill recipe: walk_thesis_pd_direct_ground_steady_soft_two_floors_paced (two floors, the speed past 1.1 m/s
# charged: nominal 0.958 m/s, soft ground 0.983, fell 0/10 and 1/10 straight; toward random goals on
# soft ground 78 %, three falls; slippery, outside its floors, two random-goal falls) on the drawn
# ground (friction 0.45-1.1x, contact time 0.8-3x, a quarter nominal), the speed paid and free up to
# 1.15 m/s, so the nominal floor may get its last 0.04 m/s.
# physics=low_friction and soft_contacts lie inside the draws: say so beside their numbers.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_steady_soft_paced_ground
  parent: skills/walk_thesis_pd_direct_ground_steady_soft_two_floors_paced
  init_from_parent: true
  change: "from walk_thesis_pd_direct_ground_steady_soft_two_floors_paced' result (its critic included), on the drawn ground (randomization=ground, a quarter nominal), speed paid and free up to 1.15 m/s (was 1.1)"
  note: ""
  claim: ""
  changes: [randomization.nominal_share, randomization.friction, randomization.contact_time, task.rewards.velocity_forward.max_speed, task.rewards.overspeed.max_speed]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
algo:
  symmetry_coef: 0.0  # no mirror loss, as the parent
  gamma: 0.98  # a shorter horizon, as walk_thesis_pd_symmetric_short
frames: 2_000_000
task:
  critic_observations:
    physics: {}  # the episode's drawn friction and softness, for the critic only
  params:
    goal_mode: mixed
    fixed_share: 0.5
    distance: 8.0  # the straight goal 8 m ahead, as walk_thesis_pd_direct_ground_far_steady
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.15}  # speed past 1.15 m/s earns nothing
    overspeed: {weight: -8.0, max_speed: 1.15}  # past the cap the walk pays twice what the velocity term paid for it
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
