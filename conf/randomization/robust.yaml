# The thesis's randomisation (randomization=thesis) widened to cover the physics a real field and
# a tired robot vary in: friction down to 0.4 of nominal (a slippery carpet is 0.5), contact time
# constants from 0.5x to 3x (hard to soft ground: 10-60 ms around MuJoCo's 20 ms), stall torque and
# no-load speed down to 0.75 (tired servos are 0.8). The held-out profiles of bezlab-eval
# (physics=strict_servo, low_friction, soft_contacts) lie inside these ranges, so a policy trained
# here is tested in-distribution there: say so beside its numbers.
defaults:
  - thesis
  - _self_

friction: {dist: uniform, low: 0.4, high: 1.3}
contact_time: {dist: uniform, low: 0.5, high: 3.0}
torque: {dist: uniform, low: 0.75, high: 1.1}
speed: {dist: uniform, low: 0.75, high: 1.1}
