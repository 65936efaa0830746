# Bez1 (bezlab.robot). Servos: position loop with duty clipped at +-stall torque, and back-EMF
# damping stall/no_load_speed (bezlab.robot.servo): the datasheet torque-speed line.
feet: flat             # flat | cleats ("new feet": soccerbot_box_sensor.urdf's four cleats)
powered: true          # false: servo torque off (no position loop, open motor circuit)
fix_bicep_mass: true   # URDF says 0.000213 kg, a unit slip for 0.213 kg (see bezlab.robot.mjcf)
fix_com_slips: true    # calve/ankle COMs without the URDF's stray e-3 (see bezlab.robot.mjcf)
servo:
  legs:                # MX-28: 2.5 N m stall, 55 rpm no load
    model: mx28
    kp: 20.0           # N m / rad before the duty saturates
    kd: 0.0            # extra derivative gain, N m s / rad (back-EMF is added on top)
    armature: 0.005    # reflected rotor inertia, kg m^2
    frictionloss: 0.05 # N m
    damping: 0.0       # passive viscous damping, N m s / rad
    torque_scale: 1.0
    speed_scale: 1.0
  arms:                # AX-12: 1.5 N m stall, 59 rpm no load
    model: ax12
    kp: 10.0
    kd: 0.0
    armature: 0.003
    frictionloss: 0.03
    damping: 0.0
    torque_scale: 1.0
    speed_scale: 1.0
  head:
    model: ax12
    kp: 10.0
    kd: 0.0
    armature: 0.003
    frictionloss: 0.03
    damping: 0.0
    torque_scale: 1.0
    speed_scale: 1.0
