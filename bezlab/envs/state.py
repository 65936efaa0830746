"""The per-step state every observation, reward and termination term reads: torch tensors [N, ...].

Fields a term does not ask for are never computed (lazy properties): a zero-weight reward or an
unused observation costs nothing. A BezState describes one control step; the env makes a new one
after each step. Its qpos/qvel fields are copies and stay valid; the fields MuJoCo derives (foot
contacts, servo targets and torques, head orientation) are copied when first read, and refuse to be
read once the batch has stepped again.

Every torch op here costs several µs on the CPU right after MuJoCo has run (its working set has
pushed torch's out of the caches), so the fields are written for few ops: one rotation matrix
per step, shared by the IMU terms and the heading.
"""

from __future__ import annotations

import torch

GRAVITY = torch.tensor([0.0, 0.0, -9.81])

# R(q) of a unit quaternion is quadratic in q: R.flatten() = (q q^T).flatten() @ _QUAT_TO_ROT.
# One outer product and one matmul give every robot's rotation matrix (a few µs for N = 256).
_QUAT_TO_ROT = torch.zeros(16, 9)
for _row, _terms in enumerate([
        [(0, 0, 1), (1, 1, 1), (2, 2, -1), (3, 3, -1)], [(1, 2, 2), (0, 3, -2)], [(1, 3, 2), (0, 2, 2)],
        [(1, 2, 2), (0, 3, 2)], [(0, 0, 1), (1, 1, -1), (2, 2, 1), (3, 3, -1)], [(2, 3, 2), (0, 1, -2)],
        [(1, 3, 2), (0, 2, -2)], [(2, 3, 2), (0, 1, 2)], [(0, 0, 1), (1, 1, -1), (2, 2, -1), (3, 3, 1)]]):
    for _a, _b, _c in _terms:
        _QUAT_TO_ROT[4 * _a + _b, _row] = _c


def rotation_matrix(q: torch.Tensor) -> torch.Tensor:
    """Body-to-world rotation matrices [N,3,3] of unit quaternions q [N,4] (w, x, y, z)."""
    return ((q[:, :, None] * q[:, None, :]).reshape(-1, 16) @ _on(_QUAT_TO_ROT, q.device)).view(-1, 3, 3)


def to_body(rot: torch.Tensor, v: torch.Tensor) -> torch.Tensor:
    """World vectors v [N,3] in the body frames of rotations rot [N,3,3]: R^T v."""
    return torch.bmm(v[:, None, :], rot)[:, 0]


def quat_rotate_inverse(q: torch.Tensor, v: torch.Tensor) -> torch.Tensor:
    """Rotate world vectors v [N,3] into the frame of unit quaternions q [N,4] (w, x, y, z)."""
    w, u = q[:, :1], q[:, 1:]
    t = 2.0 * torch.cross(u, v, dim=-1)
    return v - w * t + torch.cross(u, t, dim=-1)


def quat_rotate(q: torch.Tensor, v: torch.Tensor) -> torch.Tensor:
    """Rotate body-frame vectors v [N,3] into the world by unit quaternions q [N,4] (w, x, y, z)."""
    w, u = q[:, :1], q[:, 1:]
    t = 2.0 * torch.cross(u, v, dim=-1)
    return v + w * t + torch.cross(u, t, dim=-1)


def feet_down(foot_contact: torch.Tensor) -> torch.Tensor:
    """[N, 2] left, right from foot_contact [N, 8] (+1 / -1 per sole corner, left foot's 4 first):
    a foot is down when any of its corners touches."""
    return (foot_contact.view(-1, 2, 4) > 0).any(-1)


class lazy:
    """A field computed on first use and then stored on the instance (like functools.cached_property,
    without its per-access lock: a BezState is built, read and dropped within one control step)."""

    def __init__(self, fn):
        self.fn, self.name, self.__doc__ = fn, fn.__name__, fn.__doc__

    def __get__(self, obj, owner=None):
        if obj is None:
            return self
        value = obj.__dict__[self.name] = self.fn(obj)
        return value


def _on(table: torch.Tensor, device: torch.device) -> torch.Tensor:
    """A module constant on `device` (kept there after the first call)."""
    if table.device == device:
        return table
    key = (id(table), device)
    if key not in _CONSTANTS:
        _CONSTANTS[key] = table.to(device)
    return _CONSTANTS[key]


_CONSTANTS: dict = {}


class BezState:
    """What the robots' sensors and the task know at one control step. All tensors are [N, ...].

    Built by `from_sim` (a snapshot of the batch) or directly from tensors (tests, replays):
    `BezState(torso_pos=..., torso_quat=..., ...)` sets any field, lazy or not.
    """

    dt: float = 1 / 120
    ball_pos: torch.Tensor | None = None  # world, m (tasks with a ball)
    ball_vel: torch.Tensor | None = None
    ball_start_xy: torch.Tensor | None = None
    _sim = None  # the batch a snapshot reads its derived fields from, and its step count then
    _sim_step = 0

    def __init__(self, **fields):
        self.extras: dict = {}
        for k, v in fields.items():
            setattr(self, k, v)

    @classmethod
    def from_sim(cls, sim, prev_lin_vel_world: torch.Tensor | None, contact_height: float,
                 **task) -> "BezState":
        """Snapshot the batch: qpos/qvel now, the derived fields (one substep behind) on demand.
        Every tensor is a float32 copy on the batch's device (`sim.tensors`)."""
        s = cls(dt=sim.control_dt, **task)
        s._contact_height = contact_height
        qpos, qvel = (sim.tensors.qpos.to(torch.float32, copy=True), sim.tensors.qvel.to(torch.float32, copy=True))
        s._qpos, s._qvel = qpos, qvel
        s._prev_v = prev_lin_vel_world
        s._sim, s._sim_step = sim, sim.steps
        r, d = sim.root_qpos, sim.root_dof
        # contiguous copies: torch's small ops are several times slower on strided views
        s.torso_pos = qpos[:, r:r + 3].contiguous()  # world, m
        s.torso_quat = qpos[:, r + 3:r + 7].contiguous()  # world, (w, x, y, z)
        s.lin_vel_world = qvel[:, d:d + 3].contiguous()  # torso origin, world frame, m/s
        s.ang_vel = qvel[:, d + 3:d + 6].contiguous()  # gyro: a free joint's angular velocity is in the body frame
        s.joint_pos = qpos[:, sim.idx.joint_qpos]  # JOINT_NAMES order, rad
        s.joint_vel = qvel[:, sim.idx.joint_dof]
        if sim.has_ball:
            s.ball_pos = qpos[:, sim.ball_qpos:sim.ball_qpos + 3].contiguous()
            s.ball_vel = qvel[:, sim.ball_dof:sim.ball_dof + 3].contiguous()
        return s

    def _derived(self, name: str, read) -> torch.Tensor:
        """A float32 copy of `read(sim.tensors, sim)`, one of the batch's derived fields, valid until it steps again."""
        if self._sim is None:
            raise AttributeError(f"BezState.{name}: this state was not read from a batch; pass {name}=... "
                                 "when building it by hand")
        if self._sim.steps != self._sim_step:
            raise RuntimeError(f"BezState.{name}: this state is older than the batch: read derived fields (foot "
                               "contacts, targets, torques, head orientation) in the control step the state was made")
        return read(self._sim.tensors, self._sim).to(torch.float32, copy=True)

    @property
    def num_envs(self) -> int:
        return self.torso_pos.shape[0]

    @property
    def qpos(self) -> torch.Tensor:
        """The batch's generalised positions [N, nq] at this step (a view; built by `from_sim`)."""
        return self._qpos

    @property
    def qvel(self) -> torch.Tensor:
        """The batch's generalised velocities [N, nv] at this step (a view; built by `from_sim`)."""
        return self._qvel

    @lazy
    def torso_rot(self) -> torch.Tensor:
        """Torso-to-world rotation matrices [N,3,3]; its columns are the torso axes in the world."""
        return rotation_matrix(self.torso_quat)

    @lazy
    def lin_vel(self) -> torch.Tensor:
        """Torso linear velocity in the torso frame."""
        return to_body(self.torso_rot, self.lin_vel_world)

    @lazy
    def accel(self) -> torch.Tensor:
        """Accelerometer: finite difference of the torso velocity minus gravity, torso frame."""
        prev = self.lin_vel_world if self._prev_v is None else self._prev_v
        return to_body(self.torso_rot, (self.lin_vel_world - prev) / self.dt - _on(GRAVITY, prev.device))

    @lazy
    def gravity(self) -> torch.Tensor:
        """Unit gravity direction in the torso frame: minus the world z axis seen from the torso."""
        return -self.torso_rot[:, 2]

    @lazy
    def sole_height(self) -> torch.Tensor:
        """Height above the floor (m) of the 8 sole corners, left foot's 4 then right's; below 0 where
        a soft floor gives."""
        return self._derived("sole_height", lambda t, sim: t.site_xpos[:, sim.idx.corner_sites, 2])

    @lazy
    def foot_contact(self) -> torch.Tensor:
        """+1 touching, -1 not, for the 8 sole corners."""
        if self._sim is None and "sole_height" not in self.__dict__:  # name the field the caller asked for
            raise AttributeError("BezState.foot_contact: this state was not read from a batch; pass "
                                 "foot_contact=... when building it by hand (or sole_height=...)")
        return torch.where(self.sole_height < self._contact_height, 1.0, -1.0)

    @lazy
    def feet_down(self) -> torch.Tensor:
        """[N, 2] left, right: any of the foot's four sole corners touches."""
        return feet_down(self.foot_contact)

    @lazy
    def joint_target(self) -> torch.Tensor:
        """The servos' position targets, rad."""
        return self._derived("joint_target", lambda t, sim: t.ctrl)

    @lazy
    def joint_torque(self) -> torch.Tensor:
        """Actuator (servo) torque, N·m."""
        return self._derived("joint_torque", lambda t, sim: t.actuator_force)

    @lazy
    def stall_torque(self) -> torch.Tensor:
        """Each servo's stall torque in the profile's model, N·m [N, 18]: the nominal one under a
        randomisation (what the robot was built with, not what this episode drew)."""
        return self._derived("stall_torque", lambda t, sim: torch.as_tensor(
            sim.model.actuator_forcerange[:, 1]).expand(sim.num_envs, -1))

    @lazy
    def head_quat(self) -> torch.Tensor:
        """Head orientation in the world (w, x, y, z): its pitch is the thesis's lean metric."""
        return self._derived("head_quat", lambda t, sim: t.xquat[:, sim.head_body])

    @lazy
    def heading_axis(self) -> torch.Tensor:
        """The torso's x axis projected on the floor [N,2], not normalised: its angle is the heading."""
        return self.torso_rot[:, :2, 0]

    @lazy
    def heading_conj(self) -> torch.Tensor:
        """The heading axis as the complex conjugate hx - i hy [N]: multiplying a floor-plane vector
        x + iy by it turns the vector into the heading frame (scaled by the axis's length)."""
        return torch.view_as_complex(self.heading_axis.contiguous()).conj()

    @lazy
    def heading(self) -> torch.Tensor:
        """Yaw of the torso about the world z axis, rad."""
        return torch.atan2(self.heading_axis[:, 1], self.heading_axis[:, 0])

    @lazy
    def to_goal(self) -> torch.Tensor:
        """Vector from the torso to the goal in the floor plane, [N,2]."""
        return self.goal_xy - self.torso_pos[:, :2]

    @lazy
    def goal_distance(self) -> torch.Tensor:
        """Distance from the torso to the goal in the floor plane, [N]."""
        return torch.linalg.vector_norm(self.to_goal, dim=-1)


def read_state(sim, prev_lin_vel_world, contact_height: float, **task) -> BezState:
    """Read the batch into a BezState; `task` holds goal, start, actions and step counts."""
    return BezState.from_sim(sim, prev_lin_vel_world, contact_height, **task)
