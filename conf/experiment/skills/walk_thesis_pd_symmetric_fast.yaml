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
  note: "2 M frames, 21.7 min beside one training and a CI run (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_thesis_pd_symmetric_scratch's run of 2026-12-22 (init_from=its checkpoint, its critic included): eval seed 1000 0.910 m/s straight, 0.538 toward random goals, fell 0/10 and 0/10; seed 7 0.900 / 0.499, fell 0 and 0; head pitch 4.2 degrees, leg |da| 0.33, 1.7-1.8 % saturated (walk_thesis_pd_direct_fast, the same stage without the loss: 0.922-0.927 / 0.490-0.497, 14.5-15.5 % saturated). Held out (seed 7): low_friction 0.872 / 0.435 (97 % / 87 %), fell 0 and 1: met; soft_contacts 0.914 / 0.332, fell 9/10 and 3/10: not met. As fast as the chain without the loss at an eighth of its saturation; under 1.0 m/s: trained on in walk_thesis_pd_symmetric_short. The same stage from the same start with seed=1 (20.6 min beside one training): seed 1000 0.845 / 0.540, fell 0 and 0, 2.7 % saturated: a training seed moves the straight speed by 7 %"
  claim: ""
  changes: [curriculum.stages, frames, task.params.goal_mode, task.rewards.velocity_forward.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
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
