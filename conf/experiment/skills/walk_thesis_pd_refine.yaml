# @package _global_
# Skill recipe: skills/walk_thesis_pd_arrive_more (2 M more frames of the shipped thesis-physics
# walk's own rewards, from its run: 2 % faster) started from the shipped policy instead
# (init_from=policy:walk_thesis_pd: its actor and normaliser, a fresh critic and a fresh Adam).
# Two fine-tunes from the shipped policy with changed rewards (walk_thesis_pd_arrive_fast,
# walk_thesis_pd_stride) both walked slower than it (0.63-0.66 m/s instead of 0.83): this recipe
# tells whether the start, not the rewards, costs the speed.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_refine
  parent: skills/walk_thesis_pd_arrive_more
  init_from_parent: false
  change: "walk_thesis_pd_arrive_more from the shipped policy (fresh critic, critic_warmup 10) instead of its run"
  note: "2 M frames, 23.7 min beside one training and the test suite (AMD EPYC, one thread each), from policy:walk_thesis_pd: eval seed 1000 0.680 m/s straight, 0.429 toward random goals, fell 0/10 and 0/10, leg |da| 0.35 (0.653 / 0.382 at 1.2 M frames); walk_thesis_pd_arrive_more, the same rewards and frames from the run with its critic: 0.851 / 0.468: starting from the shipped policy, with a fresh critic, costs a fifth of the straight speed; not kept. Run again 2026-12-21, policy:walk_thesis_pd now shipping with a critic fitted to it (2 M frames, 36.5 min beside two trainings): eval seed 1000 0.844 / 0.483, fell 0 and 0; seed 7 0.840 / 0.385, fell 0 and 1; seed 2 (40) 0.850 / 0.492, fell 0/40 and 3/40; leg |da| 0.36: the fitted critic keeps the speed (as the run dir did: 0.851 / 0.468), no faster than policy:walk_thesis_pd; not shipped"
  claim: ""
  changes: [init_from, algo.critic_warmup]
init_from: policy:walk_thesis_pd
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {max_speed: 1.5}
    alive: {weight: 0.5}
    goal_reached: {weight: 0.0}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
