# Tired and worn servos on a soft, slippery field: randomization=tired_worn_soft (one fatigue draw
# for the gain, stall torque and no-load speed, 0.7-1.05; gear friction 1-2.2x; contact time
# constants 1-3x) plus the floor friction down to 0.45 of nominal (as randomization=ground).
# physics=strict_servo, low_friction (0.5) and soft_contacts (2.5x) each lie inside these ranges:
# say so beside their numbers.
defaults:
  - tired_worn_soft
  - _self_

friction: {dist: uniform, low: 0.45, high: 1.1}
