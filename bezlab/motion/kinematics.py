"""Forward kinematics of Bez for motion clips and AMP observations: batched numpy, from the MJCF.

`BezKinematics(model)` reads the kinematic tree of a compiled MuJoCo model (body offsets, joint
axes, masses) and computes body poses, key points, sole corners and the whole-body centre of mass
for a batch of `qpos` rows, without touching any `MjData`. It reproduces `mujoco.mj_kinematics`
(tests check it to 1e-9): hinge joints rotate by `qpos - qpos0` about their anchor, the free joint
sets the torso's pose. The same code serves the clips (one row per frame) and the simulator (one
row per robot), so the key points of a clip and of a replayed simulation agree exactly.

Quaternions are (w, x, y, z) everywhere, as in MuJoCo.
"""

from __future__ import annotations

from functools import lru_cache

import mujoco
import numpy as np

from bezlab.robot import constants as C
from bezlab.robot.mjcf import bez_mjcf
from bezlab.robot.rotations import quat_multiply, quat_to_mat

# Key points of the AMP observation: feet (the ankle-roll frame origin, which moves with the
# sole) and hands (the tip of the forearm box, so that the elbow angle shows). Each entry is
# (name, body, offset in the body frame). The hand offset is the far end of the forearm's
# collision box (box centre -0.06 m, half length 0.072 m); y mirrors on the right.
KEY_POINTS: tuple[tuple[str, str, tuple[float, float, float]], ...] = (
    ("left_foot", "left_foot", (0.0, 0.0, 0.0)),
    ("right_foot", "right_foot", (0.0, 0.0, 0.0)),
    ("left_hand", "left_forearm", (-0.0055, 0.0255, -0.132)),
    ("right_hand", "right_forearm", (-0.0055, -0.0255, -0.132)),
)
KEY_NAMES: tuple[str, ...] = tuple(k[0] for k in KEY_POINTS)


@lru_cache(maxsize=4)
def bez_model(feet: str = "flat", fix_bicep_mass: bool = True) -> mujoco.MjModel:
    """Bez alone (no ball) as compiled from bezlab's MJCF: the model clips are defined on."""
    return mujoco.MjModel.from_xml_string(bez_mjcf(feet=feet, ball=False, fix_bicep_mass=fix_bicep_mass))


# ----------------------------------------------------------------------------- quaternions
def quat_normalize(q: np.ndarray) -> np.ndarray:
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def quat_mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return quat_multiply(np.asarray(a), np.asarray(b))


def quat_conj(q: np.ndarray) -> np.ndarray:
    return q * np.array([1.0, -1.0, -1.0, -1.0])


def quat_from_axis_angle(axis, angle) -> np.ndarray:
    axis = np.asarray(axis, dtype=float)
    angle = np.asarray(angle, dtype=float)
    axis = axis / np.linalg.norm(axis, axis=-1, keepdims=True)
    half = angle[..., None] / 2
    return np.concatenate([np.cos(half), np.sin(half) * axis], axis=-1)


def quat_log(q: np.ndarray) -> np.ndarray:
    """Rotation vectors [..., 3] (axis * angle, angle in [0, pi]) of unit quaternions."""
    q = np.where(q[..., :1] < 0, -q, q)
    v = q[..., 1:]
    s = np.linalg.norm(v, axis=-1, keepdims=True)
    angle = 2 * np.arctan2(s, q[..., :1])
    scale = np.where(s > 1e-12, angle / np.maximum(s, 1e-300), 2.0)
    return v * scale


def quat_continuous(q: np.ndarray) -> np.ndarray:
    """Flip signs along axis 0 so that consecutive quaternions lie in the same hemisphere."""
    q = np.array(q, dtype=float)
    for i in range(1, len(q)):
        if np.dot(q[i], q[i - 1]) < 0:
            q[i] = -q[i]
    return q


def quat_slerp(a: np.ndarray, b: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Spherical interpolation between unit quaternions a, b [..., 4] at fractions t [...]."""
    t = np.asarray(t, dtype=float)[..., None]
    dot = np.sum(a * b, axis=-1, keepdims=True)
    b = np.where(dot < 0, -b, b)
    dot = np.abs(dot)
    theta = np.arccos(np.clip(dot, -1.0, 1.0))
    sin = np.sin(theta)
    near = sin < 1e-8
    safe = np.where(near, 1.0, sin)
    wa = np.where(near, 1 - t, np.sin((1 - t) * theta) / safe)
    wb = np.where(near, t, np.sin(t * theta) / safe)
    return quat_normalize(wa * a + wb * b)


def _axis_angle_mat(axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """Rodrigues: rotation matrices [N, 3, 3] about a fixed unit axis by angles [N]."""
    k = axis / np.linalg.norm(axis)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    s, c = np.sin(angle)[:, None, None], np.cos(angle)[:, None, None]
    return np.eye(3) + s * K + (1 - c) * (K @ K)


# ----------------------------------------------------------------------------- the tree
class BezKinematics:
    """Batched forward kinematics of the robot subtree (from the torso) of a compiled model.

    Works on any bezlab model (with or without a ball, flat feet or cleats): joints are found by
    name and their qpos addresses read from the model.
    """

    def __init__(self, model: mujoco.MjModel):
        self.model = model
        self.torso = model.body(C.TORSO).id
        # the torso subtree, parents before children (MuJoCo numbers bodies depth first)
        inside = {self.torso}
        for b in range(self.torso + 1, model.nbody):
            if model.body_parentid[b] in inside:
                inside.add(b)
        self.bodies = sorted(inside)
        self.root_qpos = int(model.joint("root").qposadr[0])
        self.joint_qpos = np.array([model.joint(j).qposadr[0] for j in C.JOINT_NAMES])
        self.joint_dof = np.array([model.joint(j).dofadr[0] for j in C.JOINT_NAMES])
        self.root_dof = int(model.joint("root").dofadr[0])
        self.body_mats = {b: quat_to_mat(model.body_quat[b]) for b in self.bodies}
        self.mass = np.array([model.body_mass[b] for b in self.bodies])
        self.total_mass = float(self.mass.sum())
        self.key_bodies = [model.body(b).id for _, b, _ in KEY_POINTS]
        self.key_offsets = np.array([o for _, _, o in KEY_POINTS], dtype=float)
        self.corner_sites = [model.site(s).id for s in C.FOOT_CORNER_SITES]
        for s in self.corner_sites:
            if not np.allclose(model.site_quat[s], [1, 0, 0, 0]):
                raise ValueError("foot corner sites must not be rotated")

    def _ancestors(self, wanted) -> list[int]:
        need = set()
        for b in wanted:
            while b != 0 and b not in need:
                need.add(b)
                b = self.model.body_parentid[b]
        return [b for b in self.bodies if b in need]

    def body_poses(self, qpos: np.ndarray, bodies=None) -> tuple[dict, dict]:
        """World positions {body: [N,3]} and rotations {body: [N,3,3]} for qpos [N, nq]
        (all robot bodies, or `bodies` and their ancestors)."""
        m = self.model
        qpos = np.asarray(qpos, dtype=float)
        if qpos.ndim != 2 or qpos.shape[1] != m.nq:
            raise ValueError(f"qpos must be [N, {m.nq}], got {qpos.shape}")
        order = self.bodies if bodies is None else self._ancestors(bodies)
        pos, rot = {}, {}
        for b in order:
            parent = m.body_parentid[b]
            if b == self.torso:
                p = np.broadcast_to(m.body_pos[b], (len(qpos), 3)).copy()
                R = np.broadcast_to(self.body_mats[b], (len(qpos), 3, 3)).copy()
            else:
                p = pos[parent] + rot[parent] @ m.body_pos[b]
                R = rot[parent] @ self.body_mats[b]
            for j in range(m.body_jntadr[b], m.body_jntadr[b] + m.body_jntnum[b]):
                adr, kind = m.jnt_qposadr[j], m.jnt_type[j]
                if kind == mujoco.mjtJoint.mjJNT_FREE:
                    p = qpos[:, adr:adr + 3].copy()
                    R = quat_to_mat(quat_normalize(qpos[:, adr + 3:adr + 7]))
                elif kind == mujoco.mjtJoint.mjJNT_HINGE:
                    anchor = p + R @ m.jnt_pos[j]
                    R = R @ _axis_angle_mat(m.jnt_axis[j], qpos[:, adr] - m.qpos0[adr])
                    p = anchor - R @ m.jnt_pos[j]
                else:
                    raise NotImplementedError(f"joint type {kind} of {m.joint(j).name}")
            pos[b], rot[b] = p, R
        return pos, rot

    def key_points(self, qpos: np.ndarray) -> np.ndarray:
        """Feet and hands (KEY_POINTS) in the world, [N, K, 3]."""
        pos, rot = self.body_poses(qpos, self.key_bodies)
        return np.stack([pos[b] + rot[b] @ o for b, o in zip(self.key_bodies, self.key_offsets)], 1)

    def corners(self, qpos: np.ndarray) -> np.ndarray:
        """The 8 sole corners (FOOT_CORNER_SITES order) in the world, [N, 8, 3]."""
        m = self.model
        bodies = [m.site_bodyid[s] for s in self.corner_sites]
        pos, rot = self.body_poses(qpos, bodies)
        return np.stack([pos[b] + rot[b] @ m.site_pos[s] for b, s in zip(bodies, self.corner_sites)], 1)

    def com(self, qpos: np.ndarray) -> np.ndarray:
        """Whole-robot centre of mass in the world, [N, 3] (the model's masses)."""
        m = self.model
        pos, rot = self.body_poses(qpos)
        total = sum(m.body_mass[b] * (pos[b] + rot[b] @ m.body_ipos[b]) for b in self.bodies)
        return total / self.total_mass

    def qpos(self, root_pos: np.ndarray, root_quat: np.ndarray, joint_pos: np.ndarray) -> np.ndarray:
        """qpos rows [N, nq] (the model's qpos0 elsewhere, e.g. the ball) from robot state."""
        n = len(joint_pos)
        q = np.repeat(self.model.qpos0[None].astype(float), n, axis=0)
        q[:, self.root_qpos:self.root_qpos + 3] = root_pos
        q[:, self.root_qpos + 3:self.root_qpos + 7] = root_quat
        q[:, self.joint_qpos] = joint_pos
        return q


_CACHE: dict[int, tuple[mujoco.MjModel, BezKinematics]] = {}


def kinematics_for(model: mujoco.MjModel) -> BezKinematics:
    """A cached BezKinematics per model object."""
    hit = _CACHE.get(id(model))
    if hit is None or hit[0] is not model:
        if len(_CACHE) > 16:
            _CACHE.clear()
        hit = (model, BezKinematics(model))
        _CACHE[id(model)] = hit
    return hit[1]
