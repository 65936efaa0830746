# Tired and worn servos on soft ground: randomization=tired_worn_servos (one fatigue draw for the
# gain, stall torque and no-load speed, 0.7-1.05; gear friction 1-2.2x) plus every geom's contact
# time constant 1-3x nominal (randomization=soft_ground). physics=strict_servo and soft_contacts
# (2.5x) each lie inside these ranges: say so beside their numbers.
defaults:
  - tired_worn_servos
  - _self_

contact_time: {dist: uniform, low: 1.0, high: 3.0}
