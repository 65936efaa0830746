# What every task shares (each task file starts with `defaults: [_base, _self_]`): the robot's
# fall height and its IMU's noise, set once and read by the tasks' terms as ${task.fall_height}
# and ${task.imu_noise.*}, so one override (task.fall_height=0.25) moves every fall reward and
# termination of a task together. Not a task itself.
fall_height: 0.275         # m: the torso origin below this is a fall (standing: 0.326 m)
contact_height: 0.004      # a sole corner lower than this (m) touches the floor
imu_noise:                 # Gaussian std of the IMU observations (LSM6DSOX)
  ang_vel: 0.0702          # rad/s: 0.804 % of the 500 deg/s gyro full scale
  accel: 0.0398            # g: 0.203 % of the 2 g accelerometer full scale
events: {}                 # name: {mode: reset | interval, ...} (bezlab/envs/events.py), e.g.
                           #   reference_state: {mode: reset, clips: [jump], share: 0.5}
                           #   push: {mode: interval, interval_s: [2.0, 4.0], speed: 0.3}
