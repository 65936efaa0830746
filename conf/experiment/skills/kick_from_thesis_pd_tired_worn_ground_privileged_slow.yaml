# @package _global_
# Skill recipe: kick_from_thesis_pd_tired_worn_ground_privileged (policy:kick on tired, worn servos
# and soft, slippery ground, the draws in its critic: 1.79 m/s, 10/10, fell 2/10; tired servos fell
# it 12/40 against 4/40) with the learning rate never above its start (lr_max 3e-4): in that run the
# adaptive rate climbed to 6-9e-4 and the fine-tune's falls rose after 4 M frames; a fine-tune
# should move the policy it starts from by small steps.
# Evaluated with the randomisation off. Every held-out profile lies inside the draws: say so
# beside their numbers.
# Target (issue 12): >= 1.5 m/s, 10/10 accurate, fell <= 1/10; held out >= 80 % of the speed
# and at most one extra fall in 10.
defaults:
  - override /task: kick
  - override /randomization: tired_worn_ground
  - _self_

experiment:
  name: skills/kick_from_thesis_pd_tired_worn_ground_privileged_slow
  parent: skills/kick_from_thesis_pd_tired_worn_ground_privileged
  init_from_parent: false
  change: "kick_from_thesis_pd_tired_worn_ground_privileged with the learning rate capped at its start (lr_max 3e-4)"
  note: "2026-12-24, AMD EPYC (Zen 3, family 25 model 1) 2 vCPU, 4.0 M frames, 20.6 min beside one training (one thread each, sim.nthread=1; /usr/bin/time; the parent alone on both cores: 11.9 min), seed 0, from policy:kick, its critic widened for the draws; evaluated without its randomisation; the learning rate stayed 0.6-3e-4 (the parent: 0.1-6.7e-4). Seed 7: 1.61 m/s, 10/10 accurate, fell 1/10; seed 1000: 1.60, 10/10, fell 0/10; seed 2, 40 attempts: 1.61, 40/40, fell 0/40; leg |da| 0.094-0.097, 7.2 % saturated. Held out (every profile inside its draws), seed 7: strict_servo 1.34 (84 %), 9/10, fell 0/10; low_friction 1.52 (95 %), 10/10, fell 0/10; soft_contacts 1.25 (78 %), 8/10, fell 2/10. Seed 1000: strict_servo 1.27 (79 %), 10/10, fell 0/10; low_friction 1.57 (98 %), 10/10, fell 0/10; soft_contacts 1.33 (83 %), 9/10, fell 2/10. Seed 2, 40 attempts: strict_servo 1.35 (84 %), 39/40, fell 4/40; low_friction 1.57 (98 %), 40/40, fell 0/40; soft_contacts 1.42 (88 %), 39/40, fell 4/40: every held-out target met on seed 2's 40 attempts, each profile within 2 % of 80 % or one fall of the target on seeds 7 and 1000 (soft ground 78 % on 7; tired servos 79 % and soft ground two extra falls on 1000). Shipped as policy:kick_sturdy (2026-12-24). Seed 5, 40 attempts (2026-12-24, later): 1.62, 39/40, fell 0/40; strict_servo 1.34 (83 %), 39/40, fell 1/40; low_friction 1.55 (96 %), 40/40, 0/40; soft_contacts 1.37 (85 %), 39/40, fell 4/40: every held-out target met on a second 40. Training seed 1 (20.6 min beside one): seed 7 1.58, 10/10, fell 2/10 (1000: 1.58, 10/10, fell 2/10); leg |da| 0.159; strict_servo 1.43 (91 %), 10/10, fell 1/10; low_friction 1.48 (94 %), 10/10, fell 1/10; soft_contacts 1.36 (86 %), 10/10, fell 3/10: held out, over its own two falls. Training seed 2 (20.7 min beside one): seed 7 1.44, 9/10, fell 5/10 (1000: 1.47, 10/10, fell 2/10); leg |da| 0.14; strict_servo 1.29, 10/10, fell 1/10; low_friction 1.44, 10/10, fell 1/10; soft_contacts 1.16, 8/10, fell 3/10. Training seed 3 (19.4 min beside one): seed 7 1.64, 9/10, fell 4/10 (1000: 1.64, 10/10, fell 6/10); leg |da| 0.090; strict_servo 1.38, 10/10, fell 2/10; low_friction 1.66, 9/10, fell 5/10; soft_contacts 1.31, 7/10, fell 5/10. Seed 0 again alone on both cores (sim.nthread and the update's threads at their defaults; 12.0 min with its evaluation, /usr/bin/time): seed 7 1.38, 4/10, fell 4/10 (1000: 1.37, 6/10, fell 1/10), leg |da| 0.12-0.13: the shipped kick is reproduced only with one thread each (sim.nthread=1 update_threads=1), the thread count changes the run. The shipped result came from one training seed of four: seeds 1-3 fall 2-6/10 on the nominal floor, seeds 1 and 2 are rougher (|da| 0.14-0.16)"
  claim: ""
  changes: [algo.lr_max]
init_from: policy:kick  # kick_from_thesis_pd_steady's result
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
  lr_max: 3.0e-4  # the adaptive rate never above its start (it reached 6-9e-4 in the parent)
frames: 4_000_000
task:
  episode_length_s: 5.5
  critic_observations:
    lin_vel: {}
    foot_contacts: {}
    physics: {}  # the episode's drawn factors; the critic widened for them, at zero weight
  rewards:
    velocity_to_ball: {weight: 1.0, max_speed: 0.5, until_kicked: 0.05}
    ball_velocity_forward: {weight: 3.0, min_speed: 0.0, max_speed: 1.8}
    win: {weight: 0.2, bonus: 100.0, time_scaled: false}
    velocity_after_kick: {weight: -0.5, distance: 0.1}
    height_after_kick: {weight: -5.0, target: 0.32, distance: 0.1}
    alive: {weight: 0.3}
    upright: {weight: 0.2}
    fall: {weight: -1000.0}
    action_rate: {weight: -0.4}
  terminations:
    ball_in_goal: null
    too_far: null
