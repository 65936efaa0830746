# @package _global_
# Skill recipe: skills/walk_thesis_pd_symmetric_short (the symmetric thesis-physics walk at gamma
# 0.98) with the policy's std reset to 0.12, the change that moved policy:walk_thesis_pd's chain
# closer to 1.0 m/s (skills/walk_thesis_pd_clearance_narrow): bezlab-eval measures the policy's
# mean, and a narrower policy trains on gaits closer to it.
# Target (issue 12): >= 1.0 m/s straight, >= 0.55 m/s toward random goals, fell <= 2/10, leg
# <= 14 % saturated.
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - _self_

experiment:
  name: skills/walk_thesis_pd_symmetric_narrow
  parent: skills/walk_thesis_pd_symmetric_short
  init_from_parent: true
  change: "from walk_thesis_pd_symmetric_short's result: the policy's std reset to 0.12, 1.5 M frames"
  note: "1.5 M frames, 16.0 min beside one or two trainings (one thread each, sim.nthread=1; AMD EPYC, 2 vCPU), from walk_thesis_pd_symmetric_short's run (init_from=its checkpoint, its critic included): eval seed 1000 1.029 m/s straight, 0.585 toward random goals, fell 1/10 and 0/10; seed 7 1.031 / 0.549, fell 0 and 0; seed 2 (40) 1.020 / 0.672, fell 4/40 and 1/40; head pitch 7.2-8.0 degrees, leg |da| 0.33, 3.2-3.5 % saturated (policy:walk_thesis_pd until then, skills/walk_thesis_pd_clearance_short: 1.003 / 0.563 on seed 7, 18.3 % saturated). Held out (seed 7): low_friction 0.995 / 0.502 (97 % / 91 %), fell 1 and 0: met; soft_contacts 0.937 / 0.323 (91 % / 59 %), fell 10/10 and 4/10: not met. Over 1.0 m/s straight at a sixth of the saturation of the walk it replaces, in 9.5 M frames of four stages (the old chain: 14.5 M, seven). The last three stages again from the same first stage with seed=1 (this stage 16.7 min beside one training): seed 1000 1.026 / 0.627, fell 0 and 0; seed 7 1.010 / 0.568, fell 0 and 0; 4.1-4.3 % saturated: over both targets on a second training seed; shipped as policy:walk_thesis_pd (2026-12-22). The chain timed alone on both cores with seed=3 (2026-12-22, AMD EPYC, nothing else running): 68.3 min wall-clock for the four stages with their evaluations (training 32.8 + 14.2 + 10.5 + 10.3 min at 2.2-2.5 k frames/s), over the 60-min budget: 9.5 M frames at that rate need about 66 min. It does not reproduce across training seeds: eval seed 7 0.781 / 0.467 m/s, fell 1/10 and 2/10; seed 1003 0.791 / 0.486, fell 1 and 1; walking on 0.91 m/s, fell 10/10; leg |da| 0.32, 3.6-4.7 % saturated (its first stage 0.693 / 0.417 where seed 0's gave 0.882 / 0.467) Trained again on 2026-12-23 alone on both cores (AMD EPYC (Zen 3: family 25, model 1), 2 vCPU, nothing else running; the same seed=0, two threads instead of one: a different run): about 58.5 min wall-clock for the four stages (training 27.3 + 12.2 + 9.2 + 9.1 min at 2.7 k frames/s: this machine ran the first stage 1.2 times as fast as the one that took 68.3 min), within 60 min here. Eval seed 7 0.936 / 0.510 m/s, fell 1/10 and 1/10; seed 1000 0.922 / 0.562, fell 0 and 0; leg |da| 0.27, 17.4 % saturated; low_friction 0.867 / 0.448, fell 0 and 2; soft_contacts 0.937 / 0.255, fell 10 and 6; its first stage 0.756 / 0.457 on seed 1000: under 1.0 m/s, as seed 3's run"
  claim: ""
  changes: [algo.init_from_std]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
  gamma: 0.98
  init_from_std: 0.12
frames: 1_500_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.5
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.5}
    fall: {weight: -30.0}
  terminations:
    goal_reached: {time_out: true}
