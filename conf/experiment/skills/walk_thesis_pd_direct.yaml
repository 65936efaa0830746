# @package _global_
# Skill recipe: the thesis-physics walk in one run from scratch, with the rewards the three-stage
# chain (walk_thesis_pd -> walk_thesis_pd_fast -> walk_thesis_pd_arrive, 6.5 M frames, 84 min)
# ended on: the goal a time-out (reaching it ends the attempt but keeps the value of walking on),
# no goal bonus, the forward-velocity reward paid up to 1.5 m/s, fall -30, and the thesis's
# curriculum from a straight goal to half straight and half random goals.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10, in one
# command of <= 60 min.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /curriculum: walk_mixed_goal
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct
  parent: skills/walk_thesis_pd
  init_from_parent: false
  change: "walk_thesis_pd from scratch with walk_thesis_pd_arrive's rewards (goal a time-out, cap 1.5 m/s, fall -30), straight then mixed goals, 4.5 M frames"
  note: "4.5 M frames, 74.6 min beside two or three trainings (AMD EPYC, one thread each), from scratch; the curriculum switched to mixed goals at about 0.6 M frames: eval seed 7 0.872 m/s straight, 0.452 toward random goals, fell 0/10 and 0/10; seed 1000 0.866 / 0.468, fell 0 and 0; seed 2 (40) 0.878 / 0.553, fell 0/40 and 0/40; leg |da| 0.39, 7.3 % saturated. Held out (seed 7): low_friction 0.840 / 0.391, fell 0 and 1; soft_contacts 0.573 / 0.254, fell 9/10 and 6/10 (the chain it replaces, walk_thesis_pd + _fast + _arrive, 6.5 M frames, 84 min: seed 7 0.842 / 0.416, seed 1000 0.827 / 0.457, seed 2 0.835 / 0.522, 1 fall in 60 random-goal attempts): faster on every seed, in one command; shipped as policy:walk_thesis_pd (2026-12-21) until skills/walk_thesis_pd_direct_fast trained on from it"
  claim: ""
  changes: [curriculum.stages, frames, task.rewards.fall.weight, task.rewards.velocity_forward.max_speed, task.terminations.goal_reached.time_out]
frames: 4_500_000
task:
  rewards:
    velocity_forward: {max_speed: 1.5}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
