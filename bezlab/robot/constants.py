"""Bez1 robot constants: the one place that names joints, poses, servos and bodies.

Figures come from the team's URDFs (`soccerbot_box.urdf`, `soccerbot_box_sensor.urdf`) and
the Isaac Gym task configs of the 2023 thesis. Units: m, kg, rad, N·m, rad/s.
Frames: x forward, y left, z up.
"""

from __future__ import annotations

import math

# Joint order used for observations and actions everywhere in bezlab. It is the Isaac Gym
# DOF order (alphabetical, depth first), so policies and logs line up with the thesis code.
JOINT_NAMES: tuple[str, ...] = (
    "head_motor_0",  # head yaw
    "head_motor_1",  # head pitch
    "left_arm_motor_0",  # left shoulder pitch
    "left_arm_motor_1",  # left elbow
    "left_leg_motor_0",  # left hip yaw
    "left_leg_motor_1",  # left hip roll
    "left_leg_motor_2",  # left hip pitch
    "left_leg_motor_3",  # left knee
    "left_leg_motor_4",  # left ankle pitch
    "left_leg_motor_5",  # left ankle roll
    "right_arm_motor_0",
    "right_arm_motor_1",
    "right_leg_motor_0",
    "right_leg_motor_1",
    "right_leg_motor_2",
    "right_leg_motor_3",
    "right_leg_motor_4",
    "right_leg_motor_5",
)
NUM_JOINTS = len(JOINT_NAMES)

# Joint limits (lower, upper) from the URDF; RoboCup's human-like-motion rule set them.
JOINT_LIMITS: dict[str, tuple[float, float]] = {
    "head_motor_0": (-math.pi / 2, math.pi / 2),
    "head_motor_1": (-3 * math.pi / 4, 3 * math.pi / 4),
    "left_arm_motor_0": (-math.pi / 2, 5 * math.pi / 4),
    "left_arm_motor_1": (0.0, math.pi),
    "right_arm_motor_0": (-math.pi / 2, 5 * math.pi / 4),
    "right_arm_motor_1": (0.0, math.pi),
    **{
        f"{side}_leg_motor_{i}": lim
        for side in ("left", "right")
        for i, lim in enumerate(
            [
                (-1.309, 0.524),  # hip yaw
                (-math.pi / 4, math.pi / 2),  # hip roll
                (-math.pi / 4, 3 * math.pi / 4),  # hip pitch
                (-2.793, 0.0),  # knee
                (-math.pi / 4, math.pi / 2),  # ankle pitch
                (-math.pi / 4, math.pi / 4),  # ankle roll
            ]
        )
    },
}

# "Ready" pose: the joint targets for action 0 (thesis appendix, `readyJointAngles`).
READY_POSE: dict[str, float] = {name: 0.0 for name in JOINT_NAMES} | {
    "left_leg_motor_2": 0.564,
    "left_leg_motor_3": -1.176,
    "left_leg_motor_4": 0.613,
    "right_leg_motor_2": 0.564,
    "right_leg_motor_3": -1.176,
    "right_leg_motor_4": 0.613,
    "left_arm_motor_1": 1.5,
    "right_arm_motor_1": 1.5,
}

# Servo datasheet figures. No-load speeds are given in rpm at 12 V (MX-28) / 12 V (AX-12).
RPM = 2 * math.pi / 60
SERVOS: dict[str, dict[str, float]] = {
    "mx28": {"stall_torque": 2.5, "no_load_speed": 55 * RPM, "resolution": math.radians(0.33)},
    "ax12": {"stall_torque": 1.5, "no_load_speed": 59 * RPM, "resolution": math.radians(0.29)},
    # the thesis's Isaac Gym drive (robot=thesis_pd): an ideal PD drive with a 2.5 N m effort
    # limit on every joint and no torque-speed line (no back-EMF, so no no-load speed)
    "ideal_pd": {"stall_torque": 2.5, "no_load_speed": math.inf, "resolution": 0.0},
}
# Actuator groups: legs are MX-28, arms and head AX-12 (the URDF's 2.5 / 1.5 N·m efforts).
ACTUATOR_GROUPS: dict[str, tuple[str, ...]] = {
    "legs": tuple(n for n in JOINT_NAMES if "_leg_" in n),
    "arms": tuple(n for n in JOINT_NAMES if "_arm_" in n),
    "head": tuple(n for n in JOINT_NAMES if n.startswith("head")),
}
GROUP_SERVO = {"legs": "mx28", "arms": "ax12", "head": "ax12"}

# Body and site names in the MJCF that bezlab writes (bezlab.robot.mjcf).
TORSO = "torso"
IMU_SITE = "imu"
FEET = ("left_foot", "right_foot")
# Four sole corners per foot, ordered (front-left, front-right, back-left, back-right).
FOOT_CORNER_SITES: tuple[str, ...] = tuple(
    f"{side}_foot_{corner}" for side in ("left", "right") for corner in ("fl", "fr", "bl", "br")
)
HEAD = "head"
BALL = "ball"
GOAL = "goal"

# Task-level facts.
FALL_HEIGHT = 0.275  # torso origin below this is a fall (thesis, kick_env.py)
READY_TORSO_HEIGHT = 0.324  # torso origin above the sole in the ready pose (FK)
BALL_RADIUS = 0.08
BALL_MASS = 0.3
CONTROL_HZ = 120  # the real robot's control loop
ACTION_SATURATED = 0.99  # |action| at or above this is at its bound (a tanh policy never reaches 1)

# IMU full-scale ranges used for the thesis noise (LSM6DSOX): the original code clipped the
# accelerometer at 2 g and the gyro at 500 deg/s, so noise is a percentage of those.
ACCEL_FULL_SCALE = 2 * 9.81
GYRO_FULL_SCALE = math.radians(500)
ACCEL_NOISE_FRACTION = 0.00203
GYRO_NOISE_FRACTION = 0.00804


def ready_pose_vector() -> list[float]:
    """The ready pose in JOINT_NAMES order."""
    return [READY_POSE[n] for n in JOINT_NAMES]


def joint_index(name: str) -> int:
    """Index of a joint in JOINT_NAMES, with a clear error for a name that does not exist."""
    try:
        return JOINT_NAMES.index(name)
    except ValueError:
        raise ValueError(
            f"unknown joint {name!r}; Bez's joints are: {', '.join(JOINT_NAMES)}"
        ) from None
