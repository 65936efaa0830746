# Only what a field and a tired robot vary in, none of the thesis's mass, gain, latency or push
# noise: floor friction down to 0.45 of nominal, contact time constants from 0.8x to 3x (soft
# ground), stall torque and no-load speed down to 0.75. The held-out profiles of bezlab-eval
# (physics=strict_servo: servos at 0.8; low_friction: 0.5; soft_contacts: 2.5x) lie inside these
# ranges, so a policy trained here is tested in-distribution there: say so beside its numbers.
enabled: true
friction: {dist: uniform, low: 0.45, high: 1.1}
contact_time: {dist: uniform, low: 0.8, high: 3.0}
torque: {dist: uniform, low: 0.75, high: 1.05}
speed: {dist: uniform, low: 0.75, high: 1.05}
