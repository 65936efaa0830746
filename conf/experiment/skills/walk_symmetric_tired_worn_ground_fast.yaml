# @package _global_
# Skill recipe: skills/walk_symmetric_tired_worn_ground's result (no more than one fall in 10 on
# any held-out profile, but 0.38-0.39 m/s toward random goals and 78 % of its straight speed on
# tired servos) with its speed paid half as much again (velocity_forward weight 2 -> 3).
# Target (issue 12): every held-out profile >= 80 % of the speeds, at most one extra fall in 10,
# the training-physics walk >= 0.6 / 0.4 m/s, fell <= 1/10.
defaults:
  - override /randomization: tired_worn_ground
  - _self_

experiment:
  name: skills/walk_symmetric_tired_worn_ground_fast
  parent: skills/walk_symmetric_tired_worn_ground
  init_from_parent: true
  change: "from walk_symmetric_tired_worn_ground's result: velocity_forward weight 2 -> 3, 1.5 M frames"
  note: "2026-12-23, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 1.5 M frames, 10.5 min beside one training (one thread each, sim.nthread=1), seed 0, from walk_symmetric_tired_worn_ground's run (init_from=its checkpoint; 5.5 M frames from policy:walk in all); evaluated without its randomisation (bezlab-eval's default). Seed 7: 0.660 / 0.408 m/s, fell 0 / 0; seed 1000: 0.666 / 0.436, fell 0 / 0; seed 2, 40 attempts: 0.664 / 0.491, fell 0 / 0; walking on 0.707, fell 0/10; pitch 4.3 degrees; leg |da| 0.103, 0.7 % saturated. Held out (seed 7; every profile inside its draws): strict_servo 0.565 / 0.365 (86 % / 89 %), fell 0 / 0; low_friction 0.625 / 0.346 (95 % / 85 %), fell 0 / 0; soft_contacts 0.820 / 0.430 (124 % / 105 %), fell 0 / 0 (walking on 10/10). Seed 2, 40 attempts: strict_servo 0.568 / 0.426, fell 0 / 3; low_friction 0.625 / 0.412, fell 0 / 4; soft_contacts 0.816 / 0.521, fell 0 / 1 (walking on 40/40). Every default-servo walk target of issue 12 met, training and held-out physics, on seeds 7 and 2; it costs policy:walk 15 % of its straight speed and 12 % toward random goals, and its |da| is 0.003 over the 0.10 reference. Trained again alone on both cores (2026-12-23, `bezlab-train -m +experiment/skills=walk_symmetric_tired_worn_ground_fast seed=0`, both stages from policy:walk, a different run from the same seed as it ran on two threads): 23.4 min for the two stages with their evaluations (/usr/bin/time), so 58.2 min after walk's 34.8-minute chain; seed 7 0.658 / 0.402, fell 0 / 0; seed 1000 0.657 / 0.455, fell 0 / 0; |da| 0.104; strict_servo 0.532 / 0.358 (81 % / 89 %), fell 0 / 1; low_friction 0.623 / 0.332 (95 % / 83 %), fell 0 / 1; soft_contacts 0.793 / 0.404 (121 % / 100 %), fell 0 / 1, walking on 0/10: every target met again. Shipped as policy:walk_sturdy. Other training seeds (2026-12-23, the same command with seed=1 and seed=2, the two side by side, one thread each: 40.9 and 42.0 min for both stages; evaluated with the randomisation off). seed=1: seed 7 0.660 / 0.419, fell 0 / 0; seed 1000 0.660 / 0.440, 0 / 0; |da| 0.099; strict_servo 0.564 / 0.380 (85 % / 91 %), fell 0 / 2; low_friction 0.595 / 0.297 (90 % / 71 %), 0 / 2; soft_contacts 0.831 / 0.377 (126 % / 90 %), 0 / 1, walking on 0/10; seed 2, 40 attempts: 0.661 / 0.480, 0 / 1; strict_servo 0.562 / 0.425, 0 / 4; low_friction 0.593 / 0.386 (90 % / 80 %), 0 / 5; soft_contacts 0.831 / 0.490, 0 / 3: met on 40 attempts, short on seed 7 (slippery ground toward random goals 71 %, two extra falls on two profiles). seed=2: seed 7 0.633 / 0.390, fell 0 / 0 (0.01 under the 0.4 target); seed 1000 0.637 / 0.432; seed 2, 40 attempts 0.637 / 0.465, 0 / 0; |da| 0.094; strict_servo 0.498 / 0.364 (79 % / 93 %), 0 / 0; low_friction 0.591 / 0.227 (93 % / 58 %), 0 / 3; soft_contacts 0.737 / 0.297 (116 % / 76 %), 0 / 2; seed 2, 40 attempts: strict_servo 0.497 / 0.422 (78 %), 0 / 5; low_friction 0.596 / 0.361 (78 % of its random speed), 0 / 2; soft_contacts 0.752 / 0.370 (80 %), 0 / 7: not met (random goals on slippery ground, soft-ground falls). Every seed keeps its straight walk on every profile (none of these two seeds' 300 held-out straight attempts fell); the random-goal walk on slippery or soft ground is what differs between training seeds"
  claim: ""
  changes: [frames, init_from, task.rewards.velocity_forward.weight]
init_from: null  # the parent's result (init_from_parent)
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  symmetry_coef: 1.0
frames: 1_500_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.2
  rewards:
    velocity_forward: {weight: 3.0, max_speed: 0.7}
    fall: {weight: -120.0}
    action_rate: {weight: -0.5}
  terminations:
    goal_reached: {time_out: true}
