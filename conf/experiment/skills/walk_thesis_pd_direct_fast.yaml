# @package _global_
# Skill recipe: the shipped thesis-physics walk (skills/walk_thesis_pd_direct's result, shipped
# with its critic) trained on with the forward-velocity reward doubled. The same change from the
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
  init_from_parent: false
  change: "from policy:walk_thesis_pd (walk_thesis_pd_direct's result, its critic included): velocity_forward weight 2 -> 4, half random goals, 2 M frames"
  note: ""
  claim: ""
  changes: [curriculum.stages, frames, init_from, task.params.goal_mode, task.rewards.velocity_forward.weight]
init_from: policy:walk_thesis_pd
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
