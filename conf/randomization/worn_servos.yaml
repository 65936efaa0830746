# Worn servos: randomization=servos (gain, stall torque and no-load speed drawn apart) plus the
# gears' dry friction, 1 to 2.2 times nominal. physics=strict_servo (torque and speed 0.8, kp 0.75,
# friction loss 2x) lies inside every range; of its parts, the friction loss beside the weaker drive
# fell policy:walk 4/10, and no other randomisation draws it.
enabled: true
kp: {dist: uniform, low: 0.7, high: 1.05}
torque: {dist: uniform, low: 0.75, high: 1.05}
speed: {dist: uniform, low: 0.75, high: 1.05}
frictionloss: {dist: uniform, low: 1.0, high: 2.2}
