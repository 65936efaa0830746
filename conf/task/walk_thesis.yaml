# Walk to a goal as the thesis states it: its observation table and VelocityForwardReward alone,
# with fall termination. The thesis's walk experiments (conf/experiment/walk/) start here.
# Rewards: the key is the term's name in bezlab.envs.terms.rewards, `weight` its weight
# (0 = off, costs nothing), the rest its params.
defaults:
  - _base
  - _self_

name: walk
episode_length_s: 10.0
action_scale: 0.5          # joint target = ready pose + action_scale * action, action in [-1, 1]
frozen_joints: [head_motor_0, head_motor_1]   # the original code forced head actions to 0
keep_rewards: []           # zero-weight reward terms computed anyway (a curriculum switches them on; bezlab-train adds those)
reset:
  joint_noise: 0.02        # rad, Gaussian around the ready pose
  yaw_range: 0.0           # rad, uniform heading at reset
params:
  goal_mode: fixed         # fixed: `distance` m straight ahead | random: in a `box` x `box` m square | mixed
  distance: 2.0            # Isaac Gym goalState [2, 0]
  distance_max: null       # mixed: straight goals drawn `distance`-`distance_max` m ahead (fixed: `distance`)
  box: 2.0
  min_distance: 0.3
  fixed_share: 0.5         # goal_mode mixed: the share of episodes with the fixed goal
observations:              # thesis observation table; noise is a Gaussian std
  joint_pos: {noise: 0.0}
  joint_vel: {noise: 0.0}
  ang_vel: {noise: '${task.imu_noise.ang_vel}'}
  imu_accel: {noise: '${task.imu_noise.accel}'}
  goal_dir: {noise: 0.0}
critic_observations: {}    # privileged terms the critic reads beside the observation (e.g. lin_vel: {}, foot_contacts: {})
rewards:
  velocity_forward: {weight: 1.0}      # unit(goal - robot) . v_xy
  overspeed: {weight: 0.0, max_speed: 1.1}   # speed toward the goal past max_speed (m/s): weight it negative
  start_speed: {weight: 0.0, seconds: 1.0, max_speed: null}   # speed toward the goal in the episode's first seconds: a quick start
  upright: {weight: 0.0}
  posture: {weight: 0.0}
  height: {weight: 0.0, target: 0.325}
  alive: {weight: 0.0}
  fall: {weight: 0.0, height: '${task.fall_height}'}
  goal_reached: {weight: 0.0, distance: 0.1}   # win bonus at the goal
  action_rate: {weight: 0.0}
  action_l2: {weight: 0.0}     # squared action: keeps joint targets off their bounds
  torque: {weight: 0.0}
  foot_clearance: {weight: 0.0, height: 0.03}   # single support: the swing foot's lowest corner up to 3 cm, over 3 cm
terminations:
  fall: {height: '${task.fall_height}'}
  goal_reached: {distance: 0.1}
