# Only the servos, the ground left nominal: stall torque and no-load speed down to 0.75 of
# nominal and the position gain down to 0.7 (a tired or hot MX-28). The held-out profile
# physics=strict_servo (torque and speed 0.8, kp 15 of 20 = 0.75) lies inside these ranges, except
# its doubled friction loss, which no entry varies: say so beside its numbers.
enabled: true
kp: {dist: uniform, low: 0.7, high: 1.05}
torque: {dist: uniform, low: 0.75, high: 1.05}
speed: {dist: uniform, low: 0.75, high: 1.05}
