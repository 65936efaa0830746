"""The per-step state every observation, reward and termination term reads: torch tensors [N, ...]."""

from __future__ import annotations

from dataclasses import dataclass, field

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


@dataclass
class BezState:
    """What the robots' sensors and the task know at one control step. All tensors are [N, ...]."""

    torso_pos: torch.Tensor  # world, m
    torso_quat: torch.Tensor  # world, (w, x, y, z)
    lin_vel_world: torch.Tensor  # torso origin, world frame, m/s
    lin_vel: torch.Tensor  # torso frame
    ang_vel: torch.Tensor  # torso frame, rad/s (the gyro)
    accel: torch.Tensor  # accelerometer: finite difference of velocity minus gravity, torso frame
    gravity: torch.Tensor  # unit gravity direction in the torso frame
    joint_pos: torch.Tensor  # JOINT_NAMES order, rad
    joint_vel: torch.Tensor
    joint_target: torch.Tensor
    joint_torque: torch.Tensor  # actuator force, N·m
    foot_contact: torch.Tensor  # +1 touching, -1 not, 8 corners
    head_quat: torch.Tensor
    goal_xy: torch.Tensor
    start_xy: torch.Tensor
    action: torch.Tensor
    prev_action: torch.Tensor
    episode_step: torch.Tensor  # int, steps since reset
    dt: float
    ball_pos: torch.Tensor | None = None
    ball_vel: torch.Tensor | None = None
    ball_start_xy: torch.Tensor | None = None
    extras: dict = field(default_factory=dict)

    @property
    def num_envs(self) -> int:
        return self.torso_pos.shape[0]

    @property
    def heading(self) -> torch.Tensor:
        return yaw_of(self.torso_quat)

    @property
    def to_goal(self) -> torch.Tensor:
        """Vector from the torso to the goal in the floor plane, [N,2]."""
        return self.goal_xy - self.torso_pos[:, :2]


def _t(a: np.ndarray) -> torch.Tensor:
    return torch.from_numpy(np.asarray(a, dtype=np.float32))  # a float32 copy of the view


def read_state(sim, prev_lin_vel_world: torch.Tensor | None, contact_height: float, **task) -> BezState:
    """Read the batch into a BezState; `task` holds goal, start, actions and step counts."""
    qpos, qvel = _t(sim.qpos), _t(sim.qvel)
    r, d = sim.root_qpos, sim.root_dof
    quat = qpos[:, r + 3:r + 7]
    v_world = qvel[:, d:d + 3]
    prev = v_world if prev_lin_vel_world is None else prev_lin_vel_world
    accel_world = (v_world - prev) / sim.control_dt - GRAVITY
    corners_z = _t(sim.site_xpos[:, sim.corner_sites, 2])
    state = BezState(
        torso_pos=qpos[:, r:r + 3],
        torso_quat=quat,
        lin_vel_world=v_world,
        lin_vel=quat_rotate_inverse(quat, v_world),
        ang_vel=qvel[:, d + 3:d + 6],  # a free joint's angular velocity is in the body frame
        accel=quat_rotate_inverse(quat, accel_world),
        gravity=quat_rotate_inverse(quat, GRAVITY.expand_as(v_world) / 9.81),
        joint_pos=qpos[:, sim.joint_qpos],
        joint_vel=qvel[:, sim.joint_dof],
        joint_target=_t(sim.ctrl),
        joint_torque=_t(sim.actuator_force),
        foot_contact=torch.where(corners_z < contact_height, 1.0, -1.0),
        head_quat=_t(sim.xquat[:, sim.head_body]),
        dt=sim.control_dt,
        **task,
    )
    if sim.has_ball:
        state.ball_pos = qpos[:, sim.ball_qpos:sim.ball_qpos + 3]
        state.ball_vel = qvel[:, sim.ball_dof:sim.ball_dof + 3]
    return state
