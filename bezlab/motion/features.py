"""AMP observations: what the discriminator sees of one robot state, for clips and the simulator.

One function, `amp_observation`, maps a robot state to a feature vector; the clips
(`MotionClip.amp_observations`, `TransitionSampler`) and the simulator (`amp_observation_from_sim`)
both call it, so reference and policy features are computed the same way.

Features, in order (`AMP_OBS_DIM` = 61 with the 4 key points of `kinematics.KEY_POINTS`):

| slice | size | feature |
|---|---|---|
| 0 | 1 | root (torso origin) height above the floor, m |
| 1:7 | 6 | root orientation without heading: columns x and z of R_h = Rz(-yaw) R |
| 7:10 | 3 | root linear velocity in the heading frame, m/s |
| 10:13 | 3 | root angular velocity in the heading frame, rad/s |
| 13:31 | 18 | joint positions, JOINT_NAMES order, rad |
| 31:49 | 18 | joint velocities, rad/s |
| 49:61 | 12 | feet, hands (KEY_NAMES) relative to the root, in the heading frame, m |

The heading frame is the world frame turned by the torso's yaw (`yaw_of`): it drops the absolute
position and heading on the floor (a motion is the same motion anywhere and facing anywhere) but
keeps the tilt, the height and gravity's direction. Velocities are expressed in the heading frame,
not the body frame, so that they do not mix with the torso's tilt (as in Peng et al. 2021's
"local coordinate frame of the character").
"""

from __future__ import annotations

import numpy as np
import torch

from bezlab.motion.kinematics import KEY_NAMES, kinematics_for
from bezlab.robot import constants as C
from bezlab.robot.rotations import quat_to_mat, yaw_of

NUM_KEY_POINTS = len(KEY_NAMES)
AMP_OBS_DIM = 1 + 6 + 3 + 3 + 2 * C.NUM_JOINTS + 3 * NUM_KEY_POINTS

AMP_OBS_SLICES: dict[str, slice] = {
    "root_height": slice(0, 1),
    "root_rot6": slice(1, 7),
    "root_lin_vel": slice(7, 10),
    "root_ang_vel": slice(10, 13),
    "joint_pos": slice(13, 13 + C.NUM_JOINTS),
    "joint_vel": slice(13 + C.NUM_JOINTS, 13 + 2 * C.NUM_JOINTS),
    "key_pos": slice(13 + 2 * C.NUM_JOINTS, AMP_OBS_DIM),
}


def amp_observation_names() -> list[str]:
    """A name per feature column, e.g. 'joint_vel/left_leg_motor_3' or 'key_pos/left_hand.z'."""
    names = ["root_height"] + [f"root_rot6/{c}{a}" for c in ("x", "z") for a in "xyz"]
    names += [f"root_lin_vel/{a}" for a in "xyz"] + [f"root_ang_vel/{a}" for a in "xyz"]
    names += [f"joint_pos/{j}" for j in C.JOINT_NAMES] + [f"joint_vel/{j}" for j in C.JOINT_NAMES]
    names += [f"key_pos/{k}.{a}" for k in KEY_NAMES for a in "xyz"]
    return names


def _as_tensor(x, dtype) -> torch.Tensor:
    if isinstance(x, torch.Tensor):
        return x.to(dtype)
    return torch.as_tensor(np.asarray(x), dtype=dtype)


def amp_observation(root_pos, root_quat, root_lin_vel, root_ang_vel, joint_pos, joint_vel, key_pos,
                    dtype: torch.dtype = torch.float32) -> torch.Tensor:
    """AMP features [..., AMP_OBS_DIM] of robot states given in the world frame.

    root_pos [...,3], root_quat [...,4] (w,x,y,z), root_lin_vel [...,3] and root_ang_vel [...,3]
    (both world frame), joint_pos / joint_vel [...,18] (JOINT_NAMES order), key_pos [...,K,3]
    (world). Accepts numpy arrays or tensors; computes in float64 and returns `dtype`.
    """
    f64 = torch.float64
    p, q = _as_tensor(root_pos, f64), _as_tensor(root_quat, f64)
    v, w = _as_tensor(root_lin_vel, f64), _as_tensor(root_ang_vel, f64)
    jp, jv, kp = _as_tensor(joint_pos, f64), _as_tensor(joint_vel, f64), _as_tensor(key_pos, f64)
    q = q / q.norm(dim=-1, keepdim=True)
    R = quat_to_mat(q)
    # heading: yaw of the body x axis; Rz(-yaw) takes world vectors into the heading frame
    yaw = yaw_of(q)
    c, s = torch.cos(yaw), torch.sin(yaw)
    zero, one = torch.zeros_like(c), torch.ones_like(c)
    Rh_T = torch.stack([torch.stack([c, s, zero], -1), torch.stack([-s, c, zero], -1),
                        torch.stack([zero, zero, one], -1)], -2)  # Rz(-yaw)
    R_local = Rh_T @ R
    rot6 = torch.cat([R_local[..., :, 0], R_local[..., :, 2]], dim=-1)
    v_h = (Rh_T @ v[..., None])[..., 0]
    w_h = (Rh_T @ w[..., None])[..., 0]
    rel = kp - p[..., None, :]
    key_h = (Rh_T[..., None, :, :] @ rel[..., None])[..., 0].flatten(-2)
    out = torch.cat([p[..., 2:3], rot6, v_h, w_h, jp, jv, key_h], dim=-1)
    return out.to(dtype)


def amp_observation_from_sim(sim, source: str = "fk", dtype: torch.dtype = torch.float32) -> torch.Tensor:
    """AMP features [N, AMP_OBS_DIM] of the robots of a `bezlab.envs.sim.BezSim`, now.

    Root pose, joint positions and all velocities are read from `sim.qpos` / `sim.qvel`, which are
    current after `sim.step()`. The free joint's angular velocity is in the body frame in MuJoCo;
    it is rotated into the world here.

    Key points: with `source="fk"` (default) they are computed from `sim.qpos` by
    `BezKinematics` (exact forward kinematics of the same model, no MuJoCo call, no side effect
    on the batch). The batch's own derived `xpos`/`xquat` are one physics substep behind `qpos`
    after a step (they come from the last substep's forward pass), a few mm at walking speed,
    so they are not used by default. `source="xpos"` reads them as they are: exact only right
    after `sim.batch.forward(...)`, e.g. when a clip is replayed kinematically.
    """
    kin = kinematics_for(sim.model)
    qpos, qvel = np.asarray(sim.qpos, dtype=float), np.asarray(sim.qvel, dtype=float)
    r, d = sim.root_qpos, sim.root_dof
    root_pos, root_quat = qpos[:, r:r + 3], qpos[:, r + 3:r + 7]
    lin_vel = qvel[:, d:d + 3]
    R = quat_to_mat(torch.as_tensor(root_quat / np.linalg.norm(root_quat, axis=-1, keepdims=True)))
    ang_vel = (R @ torch.as_tensor(qvel[:, d + 3:d + 6])[..., None])[..., 0]
    if source == "fk":
        key_pos = kin.key_points(qpos)
    elif source == "xpos":
        xpos, xquat = np.asarray(sim.xpos, dtype=float), np.asarray(sim.xquat, dtype=float)
        bodies = kin.key_bodies
        mats = quat_to_mat(torch.as_tensor(xquat[:, bodies])).numpy()  # [N,K,3,3]
        key_pos = xpos[:, bodies] + (mats @ kin.key_offsets[None, :, :, None])[..., 0]
    else:
        raise ValueError(f"source must be 'fk' or 'xpos', got {source!r}")
    return amp_observation(root_pos, root_quat, lin_vel, ang_vel, qpos[:, sim.joint_qpos],
                           qvel[:, sim.joint_dof], key_pos, dtype=dtype)


def amp_observation_from_state(state, model, dtype: torch.dtype = torch.float32) -> torch.Tensor:
    """AMP features from a `bezlab.envs.state.BezState` built by `from_sim` (its qpos snapshot) on
    `model` (the env's compiled model). Same values as `amp_observation_from_sim` at that step."""
    kin = kinematics_for(model)
    qpos = state.qpos.double().numpy()
    R = quat_to_mat(state.torso_quat.double() / state.torso_quat.double().norm(dim=-1, keepdim=True))
    ang_world = (R @ state.ang_vel.double()[..., None])[..., 0]
    return amp_observation(state.torso_pos, state.torso_quat, state.lin_vel_world, ang_world,
                           state.joint_pos, state.joint_vel, kin.key_points(qpos), dtype=dtype)
