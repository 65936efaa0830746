"""The servo model: stall torque, the torque-speed line, and torque off."""

import mujoco
import numpy as np
import pytest
import torch

import bezlab
from bezlab.robot import constants as C
from bezlab.robot.mjcf import bez_mjcf
from bezlab.robot.servo import apply_servos
from bezlab.envs.factory import env_config


def servo_model(**servo_overrides):
    cfg = env_config("walk", 1).robot
    model = mujoco.MjModel.from_xml_string(bez_mjcf(ball=False))
    apply_servos(model, cfg.servo)
    return model, cfg


def spin_head_yaw(model, seconds=0.12):
    """Zero gravity, robot floating: drive head yaw to its limit; return its speed."""
    model.opt.gravity[:] = 0
    d = mujoco.MjData(model)
    d.qpos[:7] = [0, 0, 1, 1, 0, 0, 0]
    a = model.actuator("head_motor_0").id
    d.ctrl[a] = C.JOINT_LIMITS["head_motor_0"][1]
    speeds = []
    while d.time < seconds:
        mujoco.mj_step(model, d)
        speeds.append(d.qvel[model.joint("head_motor_0").dofadr[0]])
    return np.array(speeds), d, a


def test_stall_torque_is_the_limit_at_large_error():
    model, _ = servo_model()
    _, d, a = spin_head_yaw(model, seconds=0.002)
    assert abs(d.actuator_force[a]) == pytest.approx(C.SERVOS["ax12"]["stall_torque"])


def test_saturated_servo_runs_at_no_load_speed_minus_friction():
    """Saturated, tau = stall - stall / w0 * w - friction: speed settles at w0 (1 - f / stall)."""
    model, cfg = servo_model()
    speeds, _, _ = spin_head_yaw(model)
    w0, stall = C.SERVOS["ax12"]["no_load_speed"], C.SERVOS["ax12"]["stall_torque"]
    expected = w0 * (1 - cfg.servo.head.frictionloss / stall)
    assert speeds[-5:].mean() == pytest.approx(expected, rel=0.05)
    # a stronger no-load speed is followed
    model2 = mujoco.MjModel.from_xml_string(bez_mjcf(ball=False))
    servo = {k: dict(v) for k, v in cfg.servo.items()}
    servo["head"]["speed_scale"] = 0.5
    apply_servos(model2, servo)
    speeds2, _, _ = spin_head_yaw(model2, seconds=0.25)
    assert speeds2[-5:].mean() == pytest.approx(0.5 * w0 * (1 - cfg.servo.head.frictionloss / stall), rel=0.05)


def test_torque_off_leaves_only_passive_forces():
    model = mujoco.MjModel.from_xml_string(bez_mjcf(ball=False))
    cfg = env_config("walk", 1).robot
    apply_servos(model, cfg.servo, powered=False)
    assert np.all(model.actuator_gainprm[:, 0] == 0) and np.all(model.actuator_biasprm[:, 1] == 0)
    dof = model.joint("left_leg_motor_3").dofadr[0]
    assert model.dof_damping[dof] == pytest.approx(cfg.servo.legs.damping)


def test_robot_stands_5s_in_ready_pose_with_zero_action():
    env = bezlab.make_env("walk", 2, seed=0)
    td = env.reset()
    lowest = np.inf
    for _ in range(int(5 * C.CONTROL_HZ)):
        td["action"] = torch.zeros(2, 18)
        out = env.step(td)
        assert not out["next", "done"].any()
        td = env.step_mdp(out)
        lowest = min(lowest, env.sim.qpos[:, 2].min())
    assert lowest > 0.30  # stays near the ready height 0.324 m
    assert (env.state.foot_contact == 1).all()  # both soles flat on the floor


def test_robot_falls_with_servos_off():
    env = bezlab.make_env("walk", 2, seed=0, robot={"powered": False})
    td = env.reset()
    fell = False
    for _ in range(2 * C.CONTROL_HZ):
        td["action"] = torch.zeros(2, 18)
        out = env.step(td)
        td = env.step_mdp(out)
        fell |= bool(out["next", "terminated"].all())
    assert fell
