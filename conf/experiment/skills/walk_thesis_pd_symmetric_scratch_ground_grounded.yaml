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
  note: "2026-12-24, AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 4.5 M frames, 33.3 min with its evaluation beside one or two trainings and the test suite (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from scratch; evaluated without its randomisation. Seed 7: 0.740 m/s straight, 0.350 toward random goals, fell 0/10 and 0/10, walking on 0.912, fell 1/10; seed 1000: 0.746 / 0.372, fell 0 and 1, walking on 0/10; leg |da| 0.34, 1.0 % saturated; an alternating walk: 14.0 touchdowns a second, 30 % of the steps on both feet, 0.4 % in flight. Held out (seed 7, both inside the final draws): low_friction 0.695 / 0.311 (94 % / 89 %), fell 0 and 0; soft_contacts 0.759 / 0.329 (103 % / 94 %), fell 0/10 and 1/10 (walking on for the episode 9/10, 1.3 % in flight there): the held-out target met over the attempts, the first thesis-physics walk to keep its feet on soft ground at a walk, but 74 % / 64 % of the speed targets (1.0 / 0.55 m/s); trained on in _fast"
  claim: ""
  changes: [task.rewards.airborne]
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
    airborne: {weight: -4.0}  # both feet off the floor, per control step
  terminations:
    goal_reached: {time_out: true}
