"""Bez's MJCF against the URDF figures (../shared/reference/bez_model_facts.md)."""

import math

import mujoco
import numpy as np
import pytest

from bezlab.robot import constants as C
from bezlab.robot.mjcf import bez_mjcf


def compile_bez(**kw):
    return mujoco.MjModel.from_xml_string(bez_mjcf(**kw))


def fk(model, joints=None):
    data = mujoco.MjData(model)
    data.qpos[:7] = [0, 0, 0, 1, 0, 0, 0]
    for name, q in (joints or {}).items():
        data.qpos[model.joint(name).qposadr[0]] = q
    mujoco.mj_kinematics(model, data)
    return data


def sole_z(model, data):
    return data.site_xpos[[model.site(s).id for s in C.FOOT_CORNER_SITES], 2].min()


def test_eighteen_actuated_joints_with_urdf_names_and_limits():
    m = compile_bez(ball=False)
    hinges = [m.joint(i).name for i in range(m.njnt) if m.jnt_type[i] == mujoco.mjtJoint.mjJNT_HINGE]
    assert sorted(hinges) == sorted(C.JOINT_NAMES) and len(hinges) == 18
    assert [m.actuator(i).name for i in range(m.nu)] == list(C.JOINT_NAMES)
    urdf = {"left_leg_motor_0": (-1.309, 0.524), "right_leg_motor_3": (-2.793, 0.0),
            "left_leg_motor_2": (-0.7854, 2.3562), "right_leg_motor_5": (-0.7854, 0.7854),
            "left_arm_motor_0": (-1.5708, 3.9270), "right_arm_motor_1": (0.0, 3.1416),
            "head_motor_1": (-2.3562, 2.3562), "head_motor_0": (-1.5708, 1.5708)}
    for name, (lo, hi) in urdf.items():
        assert m.jnt_range[m.joint(name).id] == pytest.approx([lo, hi], abs=1e-4)
        assert m.actuator_ctrlrange[m.actuator(name).id] == pytest.approx([lo, hi], abs=1e-4)
    # axes: the URDF's sign conventions (yaw and roll mirrored between the legs)
    assert m.jnt_axis[m.joint("left_leg_motor_0").id] == pytest.approx([0, 0, -1])
    assert m.jnt_axis[m.joint("right_leg_motor_0").id] == pytest.approx([0, 0, 1])
    assert m.jnt_axis[m.joint("right_leg_motor_1").id] == pytest.approx([-1, 0, 0])
    assert m.jnt_axis[m.joint("left_leg_motor_3").id] == pytest.approx([0, -1, 0])
    assert m.jnt_axis[m.joint("head_motor_1").id] == pytest.approx([0, 1, 0])


def test_total_mass_urdf_and_corrected():
    urdf = compile_bez(ball=False, fix_bicep_mass=False)
    fixed = compile_bez(ball=False)
    torso = urdf.body("torso").id
    assert urdf.body_subtreemass[torso] == pytest.approx(2.828, abs=0.002)  # the URDF's sum
    assert fixed.body_subtreemass[torso] == pytest.approx(2.828 + 2 * (0.213 - 0.000213), abs=0.002)


def test_standing_height_and_ready_torso_height():
    m = compile_bez(ball=False)
    d = fk(m)
    head = m.geom("head").id
    assert d.geom_xpos[head, 2] + m.geom_size[head, 2] - sole_z(m, d) == pytest.approx(0.500, abs=0.002)
    assert -sole_z(m, d) == pytest.approx(0.3535, abs=0.001)
    d = fk(m, C.READY_POSE)
    assert -sole_z(m, d) == pytest.approx(0.324, abs=0.001)
    # the ready pose keeps the soles flat: all eight corners at one height
    corners = d.site_xpos[[m.site(s).id for s in C.FOOT_CORNER_SITES], 2]
    assert np.ptp(corners) < 1e-3


def test_cleated_feet_add_four_cleats_per_foot():
    flat, cleats = compile_bez(ball=False), compile_bez(ball=False, feet="cleats")
    names = [cleats.body(i).name for i in range(cleats.nbody)]
    assert sum("cleat" in n for n in names) == 8
    assert cleats.body_subtreemass[1:].max() - flat.body_subtreemass[1:].max() == pytest.approx(0.04, abs=1e-6)
    # the cleats, not the sole plate, touch the floor: 2 mm lower
    assert sole_z(cleats, fk(cleats)) == pytest.approx(sole_z(flat, fk(flat)) - 0.002, abs=1e-4)


def test_ball_and_goal_marker():
    m = compile_bez(ball=True)
    ball = m.geom("ball").id
    assert m.geom_size[ball, 0] == pytest.approx(0.08)
    assert m.body_mass[m.body("ball").id] == pytest.approx(0.3)
    goal = m.geom("goal").id
    assert m.geom_contype[goal] == 0 and m.geom_conaffinity[goal] == 0  # a marker, no contact
    assert m.body_mocapid[m.body("goal").id] >= 0


def test_no_self_contact_in_ready_pose():
    """Parent/child and overlapping grandparent pairs are excluded: standing, only the soles touch."""
    m = compile_bez(ball=False)
    d = mujoco.MjData(m)
    d.qpos[:7] = [0, 0, 0.3238, 1, 0, 0, 0]  # soles 0.3 mm into the floor
    for name, q in C.READY_POSE.items():
        d.qpos[m.joint(name).qposadr[0]] = q
    mujoco.mj_forward(m, d)
    floor = m.geom("floor").id
    pairs = {(m.geom(c.geom1).name, m.geom(c.geom2).name) for c in d.contact[: d.ncon]}
    assert pairs and all(floor in (m.geom(a).id, m.geom(b).id) for a, b in pairs)
    assert m.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_FILTERPARENT == 0


def test_robot_constants_are_consistent():
    assert len(C.JOINT_NAMES) == len(set(C.JOINT_NAMES)) == 18
    assert set(C.JOINT_LIMITS) == set(C.JOINT_NAMES) == set(C.READY_POSE)
    assert sum(len(v) for v in C.ACTUATOR_GROUPS.values()) == 18
    for name, q in C.READY_POSE.items():
        lo, hi = C.JOINT_LIMITS[name]
        assert lo <= q <= hi
    assert C.SERVOS["mx28"]["no_load_speed"] == pytest.approx(55 * 2 * math.pi / 60)
    with pytest.raises(ValueError, match="unknown joint 'left_knee'.*left_leg_motor_3"):
        C.joint_index("left_knee")


def test_one_quaternion_formula_serves_numpy_and_torch():
    import numpy as np
    import torch

    from bezlab.robot.rotations import quat_to_mat, yaw_of

    q = np.random.default_rng(0).normal(size=(5, 4))
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    R = quat_to_mat(q)
    np.testing.assert_allclose(R @ np.swapaxes(R, -1, -2), np.broadcast_to(np.eye(3), (5, 3, 3)), atol=1e-12)
    np.testing.assert_allclose(quat_to_mat(torch.tensor(q)).numpy(), R, atol=1e-12)
    np.testing.assert_allclose(yaw_of(torch.tensor(q)).numpy(), yaw_of(q), atol=1e-12)
    np.testing.assert_allclose(yaw_of(q), np.arctan2(R[:, 1, 0], R[:, 0, 0]), atol=1e-12)  # body x axis heading
