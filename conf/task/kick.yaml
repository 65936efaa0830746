# Kick a ball to a goal area at (1, 0) (thesis §Kick): the ball spawns in front of Bez; the
# reward is the thesis's, VelocityForwardReward toward the ball + BallVelocityForwardReward.
# Every other term of the thesis's 33 kick experiments is listed with weight 0 (off, costs
# nothing), so an experiment only edits numbers. Term meanings: bezlab/envs/terms/kick.py.
# Switches the experiments also use, outside this file:
#   "new feet" / "old feet": robot.feet=cleats | flat (soccerbot_box_sensor.urdf's four cleats).
#   "feet": the foot-contact observation, `foot_contacts: {noise: 0.0}` under observations
#           (8 values, +1 touching, -1 not); its reward counterpart is `ground`.
#   "+ checkpoint": start from the parent experiment's policy (bezlab-train init_from=...).
defaults:
  - _base
  - _self_

name: kick
episode_length_s: 15.0     # the team's kick code (episodeLength_s 15); the scripted kick takes 8.3 s
action_scale: 1.0          # joint target = ready pose + action_scale * action, action in [-1, 1];
                           # the team's kick code added the action to the ready pose unscaled, and the
                           # scripted kick moves joints up to 1.0 rad from the ready pose
frozen_joints: [head_motor_0, head_motor_1]   # the original code forced head actions to 0
keep_rewards: []           # zero-weight reward terms computed anyway (a curriculum switches them on; bezlab-train adds those)
reset:
  joint_noise: 0.02        # rad, Gaussian around the ready pose
  yaw_range: 0.0           # rad, uniform heading at reset (ball and goal turn with the robot)
params:
  ball_distance: 0.175     # m, ball centre ahead of the torso origin (Isaac ballInitState 0.175)
  ball_lateral: 0.0        # m, to the left (negative: toward the right foot)
  ball_noise: 0.0          # m, uniform lateral offset in [-ball_noise, ball_noise]
  goal: [1.0, 0.0]         # m, from the start in the robot's frame (the thesis's goal area)
  goal_radius: 0.1         # m, the goal area: win, ball_in_goal and the accuracy metric
  bound: 1.5708            # rad, the bound of terms in `mode: variable` (curricula change it)
observations:              # thesis observation table; noise is a Gaussian std
  joint_pos: {noise: 0.0}
  joint_vel: {noise: 0.0}
  ang_vel: {noise: '${task.imu_noise.ang_vel}'}
  imu_accel: {noise: '${task.imu_noise.accel}'}
  goal_dir: {noise: 0.0}
  ball_pos: {noise: 0.0}        # ball relative to the torso, heading frame (2)
critic_observations: {}    # privileged terms the critic reads beside the observation (e.g. lin_vel: {}, foot_contacts: {})
rewards:
  velocity_to_ball: {weight: 1.0}           # unit(ball - robot) . torso v_xy
  ball_velocity_forward: {weight: 1.0}      # unit(goal - ball) . ball v_xy; weight = the table's "ball scale"
  ground: {weight: 0.0}                     # foot-contact sum (-8..8): "0.01 * ground"
  height: {weight: 0.0, target: 0.325}      # |torso z - target| all episode ("dist height")
  height_after_kick: {weight: 0.0, target: 0.325, distance: 0.1}
  velocity_after_kick: {weight: 0.0, distance: 0.1, angular: false}   # "linear velocity after 0.1 m"
  posture_after_kick: {weight: 0.0, distance: 0.1}
  dof_velocity: {weight: 0.0}               # |joint velocities| ("dof velocity": -0.001)
  win: {weight: 0.0, radius: '${task.params.goal_radius}', bonus: 100.0,
        episode_length_s: '${task.episode_length_s}', time_scaled: true}   # "100 - (100 - time)"
  death: {weight: 0.0, height: '${task.fall_height}', scale: 1.0}    # fall punishment: weight -1, scale 1 -> 2.5 / 10
  ball_out_of_bound: {weight: 0.0, mode: vector, bound: 3.1416, width: 0.1, checkpoint: null, min_travel: 0.02}
  too_far: {weight: 0.0, distance: 0.5}     # the robot left its start (the team's code: 0.5 m)
  upright: {weight: 0.0}
  posture: {weight: 0.0}
  alive: {weight: 0.0}
  fall: {weight: 0.0, height: '${task.fall_height}'}
  action_rate: {weight: 0.0}
  torque: {weight: 0.0}
terminations:
  fall: {height: '${task.fall_height}'}
  ball_in_goal: {radius: '${task.params.goal_radius}'}
  # Ball-angle bound, mode fixed | vector | distance | variable (bezlab.envs.terms.kick.BOUNDS):
  # fixed: the goal's bearing from the ball turned > bound; vector: the ball's displacement is
  # > bound off the goal vector; distance: allowed angle max(bound, atan(width / travel)), not
  # checked past `checkpoint` m; variable: vector with bound = task.params.bound (curricula).
  # bound pi: never fires (the thesis's first kicks had no bound; experiment 20 on tighten it).
  ball_out_of_bound: {mode: vector, bound: 3.1416, width: 0.1, checkpoint: null, min_travel: 0.02}
  too_far: {distance: 0.5}  # the robot's "out of bound" (the team's code: 0.5 m)
