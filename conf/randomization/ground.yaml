# Only the ground: floor friction down to 0.45 of nominal and contact time constants from 0.8x to
# 3x (soft ground), as in ground_and_servos but leaving the drives alone (for robot=thesis_pd,
# whose kd is the joints' damping: ground_and_servos' torque/speed scales would change it).
# The held-out profiles physics=low_friction (0.5) and soft_contacts (2.5x) lie inside these
# ranges, so a policy trained here is tested in-distribution there: say so beside its numbers.
enabled: true
friction: {dist: uniform, low: 0.45, high: 1.1}
contact_time: {dist: uniform, low: 0.8, high: 3.0}
