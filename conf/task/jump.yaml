# Jump (thesis §Jump): AMP only. No task reward: train with algo=amp, whose style reward comes
# from a discriminator of the built-in jump clip (bezlab/motion/data/jump.npz). The clip's lowest
# torso height is 0.294 m, so the fall termination at 0.275 m stays.
defaults:
  - _base
  - _self_

name: jump
episode_length_s: 5.0
action_scale: 1.0          # the clip's knee moves 0.53 rad from the ready pose; room for servo lag
frozen_joints: [head_motor_0, head_motor_1]
keep_rewards: []           # zero-weight reward terms computed anyway (a curriculum switches them on; bezlab-train adds those)
amp_observation: true      # ("amp_obs") [N, 61] for the discriminator (bezlab.motion.features)
reset:
  joint_noise: 0.02
  yaw_range: 0.0
params:
  goal_distance: 1.0
observations:
  joint_pos: {noise: 0.0}
  joint_vel: {noise: 0.0}
  ang_vel: {noise: '${task.imu_noise.ang_vel}'}
  imu_accel: {noise: '${task.imu_noise.accel}'}
  projected_gravity: {noise: 0.01}
  last_action: {noise: 0.0}
critic_observations: {}    # privileged terms the critic reads beside the observation (e.g. lin_vel: {}, foot_contacts: {})
rewards:                        # none of its own: AMP's style reward is added by bezlab-train
  alive: {weight: 0.0}
  airborne: {weight: 0.0}       # e.g. 1.0 with algo.amp.task_weight=0.5: pay the flight phase
terminations:
  fall: {height: '${task.fall_height}'}
