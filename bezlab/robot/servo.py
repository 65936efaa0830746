"""Dynamixel servo model, written into a compiled MjModel.

A Dynamixel is a DC motor behind a gearbox, run by a position loop whose output is a PWM duty
limited to ±100 %. Its shaft torque is

    tau = clip(kp * (target - q) - kd * qdot, -tau_stall, tau_stall) - (tau_stall / w_no_load) * qdot

The clipped part is MuJoCo's `<position>` actuator with `forcerange = ±tau_stall`; the back-EMF
part is joint damping `tau_stall / w_no_load`. Together they give the datasheet torque–speed
line: full stall torque at rest, falling linearly to zero at the no-load speed. Both halves run
inside MuJoCo's step (damping integrated implicitly), so the servo costs no Python per substep.
"""

from __future__ import annotations

from collections.abc import Mapping

import mujoco
import numpy as np

from bezlab.robot import constants as C

SERVO_FIELDS = ("kp", "kd", "armature", "frictionloss", "damping", "torque_scale", "speed_scale")


def servo_arrays(cfg: Mapping) -> dict[str, np.ndarray]:
    """Per-joint servo parameters in JOINT_NAMES order from `robot.servo` config groups.

    Returns kp, kd, stall torque, back-EMF damping, passive damping, armature, frictionloss.
    """
    unknown = set(cfg) - set(C.ACTUATOR_GROUPS)
    if unknown:
        raise ValueError(f"robot.servo has unknown groups {sorted(unknown)}; allowed: {list(C.ACTUATOR_GROUPS)}")
    out = {k: np.zeros(C.NUM_JOINTS) for k in ("kp", "kd", "stall", "back_emf", "damping", "armature", "frictionloss")}
    for group, joints in C.ACTUATOR_GROUPS.items():
        g = dict(cfg[group])
        model = g.pop("model", C.GROUP_SERVO[group])
        if model not in C.SERVOS:
            raise ValueError(f"robot.servo.{group}.model must be one of {list(C.SERVOS)}, got {model!r}")
        bad = set(g) - set(SERVO_FIELDS)
        if bad:
            raise ValueError(f"robot.servo.{group} has unknown fields {sorted(bad)}; allowed: {list(SERVO_FIELDS)}")
        spec = C.SERVOS[model]
        stall = spec["stall_torque"] * float(g.get("torque_scale", 1.0))
        speed = spec["no_load_speed"] * float(g.get("speed_scale", 1.0))
        idx = [C.joint_index(j) for j in joints]
        out["kp"][idx] = float(g["kp"])
        out["kd"][idx] = float(g.get("kd", 0.0))
        out["stall"][idx] = stall
        out["back_emf"][idx] = stall / speed
        out["damping"][idx] = float(g.get("damping", 0.0))
        out["armature"][idx] = float(g.get("armature", 0.0))
        out["frictionloss"][idx] = float(g.get("frictionloss", 0.0))
    return out


def apply_servos(model: mujoco.MjModel, cfg: Mapping, powered: bool = True) -> dict[str, np.ndarray]:
    """Write the servo model into `model` (in place). `powered=False` switches torque off:
    no position loop and an open motor circuit, so only passive damping and friction remain."""
    p = servo_arrays(cfg)
    act = np.array([model.actuator(j).id for j in C.JOINT_NAMES])
    dof = np.array([model.joint(j).dofadr[0] for j in C.JOINT_NAMES])
    on = 1.0 if powered else 0.0
    model.actuator_gainprm[act, 0] = on * p["kp"]
    model.actuator_biasprm[act, 1] = -on * p["kp"]
    model.actuator_biasprm[act, 2] = -on * p["kd"]
    model.actuator_forcerange[act, 0] = -p["stall"]
    model.actuator_forcerange[act, 1] = p["stall"]
    model.actuator_forcelimited[act] = 1
    model.dof_damping[dof] = p["damping"] + on * p["back_emf"]
    model.dof_armature[dof] = p["armature"]
    model.dof_frictionloss[dof] = p["frictionloss"]
    return p

