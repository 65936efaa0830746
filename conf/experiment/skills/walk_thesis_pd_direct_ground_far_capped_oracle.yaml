# @package _global_
# Diagnostic, not a deployable walk: walk_thesis_pd_direct_ground_far_capped (1.07 m/s, soft ground 4/10
# falls) with the episode's drawn ground (friction, contact time) in the policy's observation as well
# as the critic's, as kick_thesis_pd_ground_oracle. The robot can measure neither; the question is
# whether a thesis-physics walk over 1.0 m/s that knows the floor keeps its feet on soft ground at all
# (then an estimate from the joints' history is the way), or falls there whatever it knows (then the
# gait itself must change).
# Evaluate it with its randomisation on and the draw pinned to the profile, e.g. soft ground:
#   bezlab-eval checkpoint=<run>/checkpoint.pt randomization.nominal_share=0
#     randomization.contact_time.low=2.5 randomization.contact_time.high=2.5
#     randomization.friction.low=1 randomization.friction.high=1
# (a 2.5x draw is physics=soft_contacts: tests/test_randomization.py).
defaults:
  - override /robot: thesis_pd
  - override /sim: thesis
  - override /randomization: ground
  - _self_

experiment:
  name: skills/walk_thesis_pd_direct_ground_far_capped_oracle
  parent: skills/walk_thesis_pd_direct_ground_far_capped
  init_from_parent: true
  change: "walk_thesis_pd_direct_ground_far_capped with the drawn ground in the policy's observation too (task.observations.physics: an oracle, not a deployable walk)"
  note: "2026-12-24 (fourteenth session), AMD EPYC family 26 model 2 (Zen 5) 2 vCPU, 2.0 M frames, 16.1 min beside evaluations (one thread each, sim.nthread=1 update_threads=1; /usr/bin/time), seed 0, from walk_thesis_pd_direct_ground_far_capped's seed-0 run, its actor widened for the draws at zero weight, its critic kept (it read them already). Its run's own evaluation stopped with 'randomization is off' (bezlab-eval refused an oracle); since this session an oracle is evaluated with the draws on and every robot on the nominal physics. Evaluated with the draw pinned (seed 7, 10 attempts; nominal: the plain bezlab-eval; slippery: friction 0.5x on every geom, contact time 1x; soft: contact time 2.5x, friction 1x): nominal 1.048 / 0.453 m/s, fell 1/10 and 1/10, walking on 1.073, fell 3/10 (seed 1000: 1.062 / 0.435, 0 and 2); slippery 1.004 / 0.312 (96 % / 69 %), fell 0 and 3; soft 0.976 / 0.385 (93 % / 85 %), fell 5 and 4, walking on 9/10 fell. Blind to the profile (physics=low_friction / soft_contacts, the oracle reading the nominal factors): 0.997 / 0.389, fell 1 and 2; 0.965 / 0.378, fell 5 and 2. The walk that knows the floor falls on soft ground as often as the one that does not (far_capped: 5/10 with the same draw pinned, 4/10 and 18/40 under soft_contacts): after 2 M frames with the input, what this 1.05 m/s gait lacks on soft ground is not knowledge of the floor; the gait itself must change. A diagnostic, not a deployable walk"
  claim: ""
  changes: [task.observations.physics]
init_from: null  # the parent's result (init_from_parent)
randomization:
  nominal_share: 0.25  # a quarter of the resets keep the nominal physics, the rest draw
algo:
  symmetry_coef: 0.0  # no mirror loss, as the parent
  gamma: 0.98  # a shorter horizon, as walk_thesis_pd_symmetric_short
frames: 2_000_000
task:
  observations:
    physics: {}  # the oracle: the episode's drawn friction and softness, appended at zero weight
  critic_observations:
    physics: {}  # the episode's drawn friction and softness, for the critic only
  params:
    goal_mode: mixed
    fixed_share: 0.5
    distance: 8.0
  rewards:
    velocity_forward: {weight: 4.0, max_speed: 1.1}  # speed past 1.1 m/s earns nothing: spend it on footing
    fall: {weight: -300.0}  # about 50 steps of the top velocity reward
  terminations:
    goal_reached: {time_out: true}
