# @package _global_
# Held-out physics: tired servos - 80 % of the stall torque and no-load speed, softer loops,
# twice the friction loss.
robot:
  servo:
    legs: {kp: 15.0, torque_scale: 0.8, speed_scale: 0.8, frictionloss: 0.1}
    arms: {kp: 7.5, torque_scale: 0.8, speed_scale: 0.8, frictionloss: 0.06}
    head: {kp: 7.5, torque_scale: 0.8, speed_scale: 0.8, frictionloss: 0.06}
