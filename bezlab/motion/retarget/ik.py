"""Whole-body IK backends for retargeting: mink (if installed) or damped least squares on
MuJoCo Jacobians. Both solve torso, feet and hands targets with a posture task toward the ready
pose and the joint limits; given `step`, each hinge joint also stays within `step` rad of the
warm start (the previous frame's solution), so that a frame cannot jump to another branch of the
IK (a hip pitch snapping from one limit to the other) however the targets move."""

from __future__ import annotations

import mujoco
import numpy as np

SIDES = ("left", "right")


FOOT_COST = (30.0, 3.0)  # position, orientation cost of a foot's task (the torso's: 1.0, 0.3)


def step_bounds(q0, lower, upper, step: float | None):
    """qpos bounds [nq] of the limited hinge joints: their range, narrowed to q0 +- step."""
    if step is None:
        return lower, upper
    hinge = np.flatnonzero(upper < 1e9)  # limited joints (the free joint's bounds are +-mjMAXVAL)
    lo, hi = lower.copy(), upper.copy()
    lo[hinge] = np.maximum(lower[hinge], np.minimum(q0[hinge], upper[hinge]) - step)
    hi[hinge] = np.minimum(upper[hinge], np.maximum(q0[hinge], lower[hinge]) + step)
    return lo, hi


def mink_available() -> bool:
    try:
        import mink  # noqa: F401
        import qpsolvers
        return "daqp" in qpsolvers.available_solvers or bool(qpsolvers.available_solvers)
    except Exception:
        return False


class _MinkIK:
    """Whole-body IK with mink: torso and feet FrameTasks, a posture task, joint limits."""

    name = "mink"

    def __init__(self, model, iterations: int):
        import mink
        import qpsolvers
        self.mink = mink
        self.model = model
        self.conf = mink.Configuration(model)
        self.torso = mink.FrameTask("torso", "body", position_cost=1.0, orientation_cost=0.3)
        self.feet = {s: mink.FrameTask(f"{s}_foot", "body", position_cost=FOOT_COST[0], orientation_cost=FOOT_COST[1])
                     for s in SIDES}
        self.posture = mink.PostureTask(model, cost=1e-3)
        self.limits = [mink.ConfigurationLimit(model)]
        self.range = (self.limits[0].lower.copy(), self.limits[0].upper.copy())
        self.solver = "daqp" if "daqp" in qpsolvers.available_solvers else qpsolvers.available_solvers[0]
        self.iterations = iterations

    def solve(self, q0, torso_pos, torso_quat, feet, posture_q, step: float | None = None):
        """The pose nearest the targets, warm-started at q0 (and within `step` of it)."""
        mink = self.mink
        # the limit's bounds are what mink keeps each iterate within: narrowed around the warm start
        self.limits[0].lower, self.limits[0].upper = step_bounds(np.asarray(q0, float), *self.range, step)
        self.conf.update(q0)
        self.torso.set_target(mink.SE3.from_rotation_and_translation(mink.SO3(np.asarray(torso_quat, float)), torso_pos))
        for s, (p, qq, *w) in feet.items():
            # an optional weight per foot (a swinging one is wanted less than the stance)
            self.feet[s].set_position_cost(FOOT_COST[0] * (w[0] if w else 1.0))
            self.feet[s].set_orientation_cost(FOOT_COST[1] * (w[0] if w else 1.0))
            self.feet[s].set_target(mink.SE3.from_rotation_and_translation(mink.SO3(np.asarray(qq, float)), p))
        self.posture.set_target(posture_q)
        tasks = [self.torso, self.posture] + [self.feet[s] for s in SIDES]
        alpha, last = 1.0, None
        for _ in range(self.iterations):
            v = mink.solve_ik(self.conf, tasks, 1.0, self.solver, damping=1e-6, limits=self.limits)
            if last is not None and float(v @ last) < 0.0:
                # a step back against the last one: Gauss-Newton overshooting targets it cannot all
                # reach, which left alone swings between two poses (and so from frame to frame)
                alpha *= 0.5
            else:  # steps that agree: back towards full Gauss-Newton steps (fast convergence)
                alpha = min(1.0, 1.5 * alpha)
            self.conf.integrate_inplace(v, alpha)
            last = v
            if np.abs(v).max() < 1e-9:
                break
        return self.conf.q.copy()


class _DlsIK:
    """The same tasks by damped least squares on MuJoCo Jacobians (no extra packages)."""

    name = "dls"

    def __init__(self, model, iterations: int):
        self.model = model
        self.data = mujoco.MjData(model)
        self.iterations = iterations
        self.torso = model.body("torso").id
        self.feet = {s: model.body(f"{s}_foot").id for s in SIDES}
        lo, hi = model.jnt_range[:, 0], model.jnt_range[:, 1]
        self.limited = [(model.jnt_qposadr[j], lo[j], hi[j]) for j in range(model.njnt)
                        if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE and model.jnt_limited[j]]
        self.range = (np.full(model.nq, -1e10), np.full(model.nq, 1e10))
        for adr, a, b in self.limited:
            self.range[0][adr], self.range[1][adr] = a, b
        self.jacp = np.zeros((3, model.nv))
        self.jacr = np.zeros((3, model.nv))

    def _err_jac(self, body, p_t, q_t, wp, wr):
        d = self.data
        e_p = p_t - d.xpos[body]
        qe = np.zeros(4)
        qc = np.zeros(4)
        mujoco.mju_negQuat(qc, d.xquat[body])
        mujoco.mju_mulQuat(qe, np.asarray(q_t, float), qc)
        e_r = np.zeros(3)
        mujoco.mju_quat2Vel(e_r, qe, 1.0)
        mujoco.mj_jacBody(self.model, d, self.jacp, self.jacr, body)
        return np.concatenate([wp * e_p, wr * e_r]), np.vstack([wp * self.jacp, wr * self.jacr])

    def solve(self, q0, torso_pos, torso_quat, feet, posture_q, step: float | None = None):
        """The pose nearest the targets, warm-started at q0 (and within `step` of it)."""
        m, d = self.model, self.data
        q = np.array(q0, dtype=float)
        lower, upper = step_bounds(q, *self.range, step)
        w_post = 1e-3  # weights as mink applies its costs (residual times cost)
        for _ in range(self.iterations):
            d.qpos[:] = q
            mujoco.mj_kinematics(m, d)
            mujoco.mj_comPos(m, d)
            es, Js = [], []
            e, J = self._err_jac(self.torso, torso_pos, torso_quat, 1.0, 0.3)
            es.append(e), Js.append(J)
            for s, (p, qq, *w) in feet.items():
                e, J = self._err_jac(self.feet[s], p, qq, *(c * (w[0] if w else 1.0) for c in FOOT_COST))
                es.append(e), Js.append(J)
            dq_post = np.zeros(m.nv)
            mujoco.mj_differentiatePos(m, dq_post, 1.0, q, posture_q)
            es.append(w_post * dq_post), Js.append(w_post * np.eye(m.nv))
            e, J = np.concatenate(es), np.vstack(Js)
            dv = np.linalg.solve(J.T @ J + 1e-12 * np.eye(m.nv), J.T @ e)
            mujoco.mj_integratePos(m, q, dv, 1.0)
            for adr, _, _ in self.limited:
                q[adr] = min(max(q[adr], lower[adr]), upper[adr])
            if np.abs(dv).max() < 1e-9:
                break
        return q


def make_ik(model, backend: str, iterations: int):
    if backend == "auto":
        backend = "mink" if mink_available() else "dls"
    if backend == "mink":
        if not mink_available():
            raise RuntimeError("mink is not installed: pip install -e '.[retarget]' (or use backend 'dls')")
        return _MinkIK(model, iterations)
    if backend == "dls":
        return _DlsIK(model, iterations)
    raise ValueError(f"unknown IK backend {backend!r}; use mink, dls or auto")


# ----------------------------------------------------------------------------- the build
