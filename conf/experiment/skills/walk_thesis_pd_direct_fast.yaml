# @package _global_
# Skill recipe: the thesis-physics walk of skills/walk_thesis_pd_direct (its result, its critic
# included: init_from_parent, so the chain up to policy:walk_thesis_pd is one multirun) trained on
# with the forward-velocity reward doubled. The same change from the
# earlier shipped walk under a fresh critic made it slower (skills/walk_thesis_pd_arrive_fast):
# here the critic is the one that trained the policy, so the change is tested alone.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_fast
  parent: skills/walk_thesis_pd_direct
  init_from_parent: true
  change: "from policy:walk_thesis_pd (walk_thesis_pd_direct's result, its critic included): velocity_forward weight 2 -> 4, half random goals, 2 M frames"
  note: "2 M frames, 23.4 min beside one training (AMD EPYC, one thread each), from policy:walk_thesis_pd (walk_thesis_pd_direct's result, its critic included): eval seed 7 0.922 m/s straight, 0.490 toward random goals, fell 0/10 and 0/10; seed 1000 0.927 / 0.497, fell 0 and 1; seed 2 (40) 0.924 / 0.598, fell 0/40 and 1/40; leg |da| 0.36, 14.5-15.5 % saturated (walk_thesis_pd_direct: 0.866-0.878 / 0.452-0.553, no falls, 7 % saturated). Held out (seed 7): low_friction 0.895 / 0.434, fell 0 and 0; soft_contacts 0.462 / 0.244, fell 10/10 and 7/10: 6 % faster straight and 8-10 % toward random goals than the walk it started from; shipped as policy:walk_thesis_pd (2026-12-21)"
  claim: ""
  changes: [curriculum.stages, frames, task.params.goal_mode, task.rewards.velocity_forward.weight]
init_from: null  # the parent's result (init_from_parent); its 2026-12-21 run read it as policy:walk_thesis_pd
frames: 2_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
