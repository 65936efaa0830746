# @package _global_
# Skill recipe: skills/walk_commands (goals as commands: 0.36-0.40 m/s toward random goals, but it
# fell 3-7 times in 10) with an asymmetric critic: the value function reads the true torso
# velocity and the sole contacts beside the policy's observation (task.critic_observations; the
# policy's inputs do not change). Every penalty that stopped the falls also cost the speed; this
# asks whether a better value estimate near falls (where the IMU alone is ambiguous) does better.
# Target (issue 12): >= 0.4 m/s toward random goals, >= 0.6 m/s straight, fell <= 1/10.
experiment:
  name: skills/walk_commands_critic
  parent: skills/walk_commands
  init_from_parent: false
  change: "walk_commands with a privileged critic (true torso velocity, sole contacts)"
  note: "3 M frames, 15.9 min beside one training (AMD EPYC, 1 thread each): eval seed 1000 0.384 m/s straight, 0.253 toward random goals (progress -0.03 m/s), fell 0/10 and 2/10, no goal reached (walk_commands on seed 1000: 0.491 / 0.399, fell 3 and 6): fewer falls but slower than walk_commands and than the shipped walk; not kept"
  claim: ""
  changes: [task.critic_observations]
init_from: policy:walk
algo:
  loc_bound: null  # unbounded, as this recipe trained before algo.loc_bound's default (2026-12-24)
  critic_warmup: 10
frames: 3_000_000
task:
  params:
    goal_mode: mixed
    fixed_share: 0.2
  critic_observations:
    lin_vel: {}
    foot_contacts: {}
  rewards:
    velocity_forward: {max_speed: 0.7}
    goal_reached: {weight: 5.0}
    fall: {weight: -60.0}
  terminations:
    goal_reached: null
  events:
    next_goal: {mode: step, distance: 0.1}
