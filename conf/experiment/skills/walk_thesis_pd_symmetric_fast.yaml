# @package _global_
# Skill recipe: skills/walk_thesis_pd_symmetric_scratch (the thesis-physics walk learnt with the
# mirror-symmetry loss: 0.87-0.88 m/s at 0.6-0.9 % saturated) trained on with
# walk_thesis_pd_direct_fast's change, the one that made policy:walk_thesis_pd's chain faster:
# the forward-velocity reward doubled and half the goals random. The loss stays on, so the
# question is whether the speed comes without the lopsided, saturated posture (18 %).
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10, leg
# <= 14 % saturated.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_fast
  parent: skills/walk_thesis_pd_symmetric_scratch
  init_from_parent: true
  change: "from walk_thesis_pd_symmetric_scratch's result (its critic included): velocity_forward weight 2 -> 4, half random goals, 2 M frames"
  note: ""
  claim: ""
  changes: [curriculum.stages, frames, task.params.goal_mode, task.rewards.velocity_forward.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  symmetry_coef: 1.0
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
