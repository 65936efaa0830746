# MuJoCo physics. Timestep = 1 / (control_hz * substeps): 120 Hz control (the real robot's loop)
# and 2 physics steps per control step, i.e. 1/240 s.
control_hz: 120
substeps: 2
backend: c            # c: MuJoCo's C engine (mujoco.batch) | warp: MuJoCo Warp, GPU (pip install -e ".[gpu]")
nthread: 0            # mujoco.batch threads (backend c); 0 = all cores
solver: newton        # newton | cg | pgs
integrator: implicitfast  # implicitfast | implicit | euler | rk4
cone: pyramidal       # pyramidal | elliptic
iterations: 50
floor_friction: 1.0   # Isaac Gym plane: static/dynamic friction 1.0
contact_solref: [0.02, 1.0]  # MuJoCo default: time constant 20 ms, critically damped
