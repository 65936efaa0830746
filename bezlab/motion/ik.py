"""Inverse kinematics of Bez's legs (MuJoCo Jacobians, damped least squares) and COM tracking.

Each leg is a 6-DOF chain (hip yaw, roll, pitch, knee, ankle pitch, roll), so a full foot pose
(position and orientation of the `<side>_foot` body) fixes its six joints. `LegIK.solve` places
both feet for a given torso pose; `LegIK.solve_com` also moves the torso so that the whole-body
centre of mass reaches a target (fixed-point iteration on the torso position, IK inside), which
is how the generated clips make the COM follow an exact ballistic parabola in flight.
"""

from __future__ import annotations

import mujoco
import numpy as np

from bezlab.motion.kinematics import bez_model, quat_conj, quat_log, quat_mul
from bezlab.robot import constants as C

SIDES = ("left", "right")


class IKError(RuntimeError):
    pass


class LegIK:
    def __init__(self, model: mujoco.MjModel | None = None):
        self.model = bez_model() if model is None else model
        m = self.model
        self.data = mujoco.MjData(m)
        self.root_qpos = int(m.joint("root").qposadr[0])
        self.joint_qpos = np.array([m.joint(j).qposadr[0] for j in C.JOINT_NAMES])
        self.torso = m.body(C.TORSO).id
        self.foot = {s: m.body(f"{s}_foot").id for s in SIDES}
        self.leg_cols = {s: [C.JOINT_NAMES.index(f"{s}_leg_motor_{i}") for i in range(6)] for s in SIDES}
        self.leg_dofs = {s: np.array([m.joint(f"{s}_leg_motor_{i}").dofadr[0] for i in range(6)]) for s in SIDES}
        self._jacp = np.zeros((3, m.nv))
        self._jacr = np.zeros((3, m.nv))

    def _set(self, root_pos, root_quat, joints) -> None:
        d = self.data
        d.qpos[:] = self.model.qpos0
        d.qpos[self.root_qpos:self.root_qpos + 3] = root_pos
        d.qpos[self.root_qpos + 3:self.root_qpos + 7] = root_quat
        d.qpos[self.joint_qpos] = joints
        mujoco.mj_kinematics(self.model, d)
        mujoco.mj_comPos(self.model, d)

    def com(self, root_pos, root_quat, joints) -> np.ndarray:
        self._set(root_pos, root_quat, joints)
        return self.data.subtree_com[self.torso].copy()

    def foot_pose(self, side: str, root_pos, root_quat, joints) -> tuple[np.ndarray, np.ndarray]:
        self._set(root_pos, root_quat, joints)
        b = self.foot[side]
        return self.data.xpos[b].copy(), self.data.xquat[b].copy()

    def solve(self, root_pos, root_quat, joints, feet: dict, tol: float = 1e-11, max_iter: int = 60,
              damping: float = 1e-6) -> np.ndarray:
        """Joint angles [18] (legs changed, the rest as in `joints`) that put each foot body at
        feet[side] = (position [3], quaternion [4]) with the torso at (root_pos, root_quat)."""
        q = np.array(joints, dtype=float)
        err = np.inf
        for _ in range(max_iter):
            self._set(root_pos, root_quat, q)
            err = 0.0
            for side, (p_t, q_t) in feet.items():
                b = self.foot[side]
                e = np.concatenate([p_t - self.data.xpos[b],
                                    quat_log(quat_mul(np.asarray(q_t, float), quat_conj(self.data.xquat[b])))])
                err = max(err, float(np.abs(e).max()))
                mujoco.mj_jacBody(self.model, self.data, self._jacp, self._jacr, b)
                Jm = np.vstack([self._jacp[:, self.leg_dofs[side]], self._jacr[:, self.leg_dofs[side]]])
                dq = Jm.T @ np.linalg.solve(Jm @ Jm.T + damping ** 2 * np.eye(6), e)
                q[self.leg_cols[side]] += dq
            if err < tol:
                return q
        raise IKError(f"leg IK did not converge (residual {err:.2e}); a foot target is out of reach")

    def solve_com(self, com_target, root_quat, joints, root_init, feet: dict, axes=(0, 1, 2),
                  tol: float = 1e-11, max_iter: int = 60) -> tuple[np.ndarray, np.ndarray]:
        """Torso position and joints such that the COM reaches com_target along `axes`, the feet
        at their (world) targets `feet` as in `solve`; the other root axes stay at root_init."""
        root = np.array(root_init, dtype=float)
        q = np.array(joints, dtype=float)
        axes = list(axes)
        for _ in range(max_iter):
            q = self.solve(root, root_quat, q, feet)
            c = self.com(root, root_quat, q)
            e = np.asarray(com_target, float)[axes] - c[axes]
            if np.abs(e).max() < tol:
                return root, q
            root[axes] += e
        raise IKError(f"COM tracking did not converge (residual {np.abs(e).max():.2e})")
