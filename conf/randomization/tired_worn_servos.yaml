# Tired and worn servos: one fatigue draw scales the position gain, stall torque and no-load speed
# together (0.7 to 1.05 of nominal, as randomization=tired_servos), and the gears' dry friction is
# drawn apart (1 to 2.2 times nominal, as randomization=worn_servos); the ground nominal.
# physics=strict_servo (gain 0.75, torque and speed 0.8, friction loss 2x) is a fatigue near 0.8
# with a doubled friction loss: every value at strict_servo's or weaker is drawn 2.4 % of the time
# (worn_servos, drawing the four apart: 0.07 %). Inside every range: say so beside its numbers.
enabled: true
fatigue: {dist: uniform, low: 0.7, high: 1.05}
frictionloss: {dist: uniform, low: 1.0, high: 2.2}
