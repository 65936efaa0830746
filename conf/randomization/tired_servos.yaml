# The servos tire together: one draw (fatigue) scales the position gain, stall torque and no-load
# speed at once, from 0.7 to 1.05 of nominal; the ground nominal. physics=strict_servo (torque and
# speed 0.8, kp 0.75) is a fatigue near 0.8, inside the range, but for its doubled friction loss,
# which no entry varies: say so beside its numbers. (randomization=servos draws the three apart,
# and reached strict_servo's corner 0.4 % of the time.)
enabled: true
fatigue: {dist: uniform, low: 0.7, high: 1.05}
