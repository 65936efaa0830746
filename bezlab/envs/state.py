"""The per-step state every observation, reward and termination term reads: torch tensors [N, ...].

Fields a term does not ask for are never computed (lazy properties): a zero-weight reward or an
unused observation costs nothing. A BezState describes one control step; the env makes a new one
after each step.
"""

from __future__ import annotations

from functools import cached_property

import numpy as np
import torch

GRAVITY = torch.tensor([0.0, 0.0, -9.81])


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


def yaw_of(q: torch.Tensor) -> torch.Tensor:
    """Heading angle of quaternions q [N,4] (w, x, y, z) about the world z axis."""
    w, x, y, z = q.unbind(-1)
    return torch.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def _t(a: np.ndarray) -> torch.Tensor:
    return torch.from_numpy(np.asarray(a, dtype=np.float32))  # a float32 copy


class BezState:
    """What the robots' sensors and the task know at one control step. All tensors are [N, ...].

    Built by `from_sim` (a snapshot of the batch) or directly from tensors (tests, replays):
    `BezState(torso_pos=..., torso_quat=..., ...)` sets any field, lazy or not.
    """

    dt: float = 1 / 120
    ball_pos: torch.Tensor | None = None  # world, m (tasks with a ball)
    ball_vel: torch.Tensor | None = None
    ball_start_xy: torch.Tensor | None = None

    def __init__(self, **fields):
        self.extras: dict = {}
        for k, v in fields.items():
            setattr(self, k, v)

    @classmethod
    def from_sim(cls, sim, prev_lin_vel_world: torch.Tensor | None, contact_height: float,
                 **task) -> "BezState":
        """Snapshot the batch: qpos/qvel now, the derived fields (one substep behind) on demand."""
        s = cls(dt=sim.control_dt, **task)
        s._contact_height = contact_height
        s._qpos, s._qvel = _t(sim.qpos), _t(sim.qvel)
        s._prev_v = prev_lin_vel_world
        r, d = sim.root_qpos, sim.root_dof
        s.torso_pos = s._qpos[:, r:r + 3]  # world, m
        s.torso_quat = s._qpos[:, r + 3:r + 7]  # world, (w, x, y, z)
        s.lin_vel_world = s._qvel[:, d:d + 3]  # torso origin, world frame, m/s
        s.ang_vel = s._qvel[:, d + 3:d + 6]  # gyro: a free joint's angular velocity is in the body frame
        s.joint_pos = s._qpos[:, sim.joint_qpos]  # JOINT_NAMES order, rad
        s.joint_vel = s._qvel[:, sim.joint_dof]
        if sim.has_ball:
            s.ball_pos = s._qpos[:, sim.ball_qpos:sim.ball_qpos + 3]
            s.ball_vel = s._qvel[:, sim.ball_dof:sim.ball_dof + 3]
        # derived fields are copied now: the batch's views change at the next step
        s._corner_z = _t(sim.site_xpos[:, sim.corner_sites, 2])
        s._ctrl, s._force = _t(sim.ctrl), _t(sim.actuator_force)
        s._head_quat = _t(sim.xquat[:, sim.head_body])
        return s

    @property
    def num_envs(self) -> int:
        return self.torso_pos.shape[0]

    @cached_property
    def lin_vel(self) -> torch.Tensor:
        """Torso linear velocity in the torso frame."""
        return quat_rotate_inverse(self.torso_quat, self.lin_vel_world)

    @cached_property
    def accel(self) -> torch.Tensor:
        """Accelerometer: finite difference of the torso velocity minus gravity, torso frame."""
        prev = self.lin_vel_world if self._prev_v is None else self._prev_v
        return quat_rotate_inverse(self.torso_quat, (self.lin_vel_world - prev) / self.dt - GRAVITY)

    @cached_property
    def gravity(self) -> torch.Tensor:
        """Unit gravity direction in the torso frame."""
        return quat_rotate_inverse(self.torso_quat, (GRAVITY / 9.81).expand_as(self.lin_vel_world))

    @cached_property
    def foot_contact(self) -> torch.Tensor:
        """+1 touching, -1 not, for the 8 sole corners."""
        return torch.where(self._corner_z < self._contact_height, 1.0, -1.0)

    @cached_property
    def joint_target(self) -> torch.Tensor:
        return self._ctrl

    @cached_property
    def joint_torque(self) -> torch.Tensor:
        """Actuator (servo) torque, N·m."""
        return self._force

    @cached_property
    def head_quat(self) -> torch.Tensor:
        """Head orientation in the world (w, x, y, z): its pitch is the thesis's lean metric."""
        return self._head_quat

    @cached_property
    def heading(self) -> torch.Tensor:
        return yaw_of(self.torso_quat)

    @cached_property
    def to_goal(self) -> torch.Tensor:
        """Vector from the torso to the goal in the floor plane, [N,2]."""
        return self.goal_xy - self.torso_pos[:, :2]

    @cached_property
    def goal_distance(self) -> torch.Tensor:
        """Distance from the torso to the goal in the floor plane, [N]."""
        return self.to_goal.norm(dim=-1)


def read_state(sim, prev_lin_vel_world, contact_height: float, **task) -> BezState:
    """Read the batch into a BezState; `task` holds goal, start, actions and step counts."""
    return BezState.from_sim(sim, prev_lin_vel_world, contact_height, **task)
