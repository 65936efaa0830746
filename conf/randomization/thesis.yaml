# Domain randomisation after the original code (isaacgym_cfg: mass x U(0.5, 1.5), friction
# x U(0.7, 1.3), gravity + N(0, 0.4), stiffness x U(0.5, 1.5)) plus the servo, latency, IMU bias
# and push terms the thesis's future work asks for. Drawn per robot at every reset.
enabled: true
mass: {dist: uniform, low: 0.5, high: 1.5}
com: {dist: gaussian, mean: 0.0, std: 0.005}       # torso COM offset, m
friction: {dist: uniform, low: 0.7, high: 1.3}
gravity: {dist: gaussian, mean: 0.0, std: 0.4}      # added to each gravity component, m/s^2
kp: {dist: uniform, low: 0.5, high: 1.5}
torque: {dist: uniform, low: 0.8, high: 1.1}        # stall torque scale (battery voltage, wear)
speed: {dist: uniform, low: 0.8, high: 1.1}         # no-load speed scale
latency: {dist: uniform, low: 0, high: 2}           # actuation delay, control steps (rounded)
imu_bias: {dist: gaussian, mean: 0.0, std: 0.02}    # gyro rad/s and accelerometer m/s^2
push: {dist: gaussian, mean: 0.0, std: 0.3, interval_s: 4.0}   # xy velocity kick, m/s
