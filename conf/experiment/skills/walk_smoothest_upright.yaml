# @package _global_
# Skill recipe: skills/walk_smoothest_steady_more (shipped as policy:walk: 0.65 m/s straight,
# 0.41-0.49 toward random goals, no fall in 90 straight attempts) trained on to lean less: it walks
# with the head pitched 17 degrees (the thesis's walk: 6), and on soft ground (physics=
# soft_contacts) it pitches to 23, speeds up and falls forward in 10/10 straight attempts, at
# 1.3-2.1 s. `flat_orientation` -3 pays for the torso's squared tilt (17 degrees: -0.26 a step;
# `upright`, a cosine, changes by 0.03 between 17 and 8 degrees and cannot tell them apart).
# Target (issue 12): >= 0.6 m/s straight, >= 0.4 m/s toward random goals, fell <= 1/10; held out
# >= 80 % of every speed and at most one extra fall in 10.
defaults:
  - _self_

experiment:
  name: skills/walk_smoothest_upright
  parent: skills/walk_smoothest_steady_more
  init_from_parent: true
  change: "from walk_smoothest_steady_more's result: flat_orientation -3 (the torso's squared tilt)"
  note: "1.5 M frames, 6.3 min beside one training (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_smoothest_steady_more's run (policy:walk; init_from=its checkpoint): eval seed 1000 0.665 m/s straight, 0.427 toward random goals, fell 0/10 and 0/10; seed 7 0.665 / 0.387, fell 0 and 0; seed 2 (40) 0.667 / 0.424, fell 0/40 and 3/40; head pitch 10.3-10.5 degrees (17), leg |da| 0.074, 8.2 % saturated. Held out (seed 7): strict_servo 0.453 / 0.294, fell 1/10 and 1/10 (seed 2, 40: 0.454 / 0.350, fell 3/40 and 4/40); low_friction 0.626 / 0.283, fell 0 and 2; soft_contacts 0.597 / 0.313, fell 8/10 and 3/10 (policy:walk, seed 7: strict 0.444 / 0.342, fell 4 and 3; low 0.661 / 0.411, 0 and 2; soft 0.722 / 0.396, 10 and 2): fewer falls on tired servos and soft ground for a slower turning walk; trained on as _more"
  claim: ""
  changes: [task.rewards.flat_orientation]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 0
frames: 1_500_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.2
  rewards:
    velocity_forward: {max_speed: 0.7}
    fall: {weight: -120.0}
    action_rate: {weight: -0.5}
    flat_orientation: {weight: -3.0}
  terminations:
    goal_reached: {time_out: true}
