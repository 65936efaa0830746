"""Observation terms: `(state) -> tensor [N, k]`. The thesis table's terms, chosen by config."""

from __future__ import annotations

import torch

from bezlab.envs.state import BezState
from bezlab.envs.terms.registry import Registry

OBSERVATIONS = Registry("observation")
observation = OBSERVATIONS.register


def _in_heading_frame(s: BezState, xy: torch.Tensor) -> torch.Tensor:
    """Floor-plane world vectors [N,2] in the robot's heading frame, as complex numbers x + iy [N],
    scaled by the length of `s.heading_axis`. One complex product is the 2-D rotation: fewer torch
    ops than writing out the dot and cross products (each op costs µs right after the physics)."""
    return torch.view_as_complex(xy.contiguous()) * s.heading_conj


@observation
def joint_pos(s: BezState) -> torch.Tensor:
    """Joint positions relative to the ready pose (18)."""
    return s.joint_pos - s.extras["ready_pose"]


@observation
def joint_vel(s: BezState) -> torch.Tensor:
    """Joint velocities (18)."""
    return s.joint_vel


@observation
def ang_vel(s: BezState) -> torch.Tensor:
    """Gyro: torso angular velocity in the torso frame (3)."""
    return s.ang_vel


@observation
def imu_accel(s: BezState) -> torch.Tensor:
    """Accelerometer: finite-difference torso acceleration minus gravity, torso frame (3)."""
    return s.accel


@observation
def lin_vel(s: BezState) -> torch.Tensor:
    """Torso linear velocity in the torso frame (3); privileged, the robot has no such sensor."""
    return s.lin_vel


@observation
def projected_gravity(s: BezState) -> torch.Tensor:
    """Unit gravity direction in the torso frame (3), as an IMU orientation filter gives it."""
    return s.gravity


@observation
def goal_dir(s: BezState) -> torch.Tensor:
    """Unit vector to the goal in the robot's heading frame (2): (1, 0) is straight ahead."""
    return torch.view_as_real(_in_heading_frame(s, s.to_goal).sgn())  # sgn(z) = z / |z|, 0 at 0


@observation
def ball_pos(s: BezState) -> torch.Tensor:
    """Ball position relative to the torso in the heading frame, xy (2)."""
    rel = _in_heading_frame(s, s.ball_pos[:, :2] - s.torso_pos[:, :2])
    return torch.view_as_real(rel / s.heading_conj.abs().clamp_min(1e-9))


@observation
def foot_contacts(s: BezState) -> torch.Tensor:
    """Four sole corners per foot, +1 touching and -1 not (8)."""
    return s.foot_contact


@observation
def last_action(s: BezState) -> torch.Tensor:
    """The action just applied (18): the policy choosing the next one sees its last choice."""
    return s.action


@observation
class servo_error_history:
    """The servos' position error (target - joint position) over the last `steps` control steps,
    newest first, in units of `scale` rad (18 x steps): how the servos have been following, from
    which a policy can tell tired or worn servos; stateful, each robot's history refills with its
    first reading of an episode (episode step 0)."""

    def __init__(self, steps: int = 3, scale: float = 0.05):
        if isinstance(steps, bool) or not isinstance(steps, int) or steps < 1:
            raise ValueError(f"task.observations.servo_error_history.steps must be an integer >= 1, got {steps!r}")
        if not scale > 0:
            raise ValueError(f"task.observations.servo_error_history.scale must be > 0, got {scale!r}")
        self.steps, self.scale = steps, scale
        self.history: torch.Tensor | None = None  # [N, steps, 18], newest first
        self.seen_step: torch.Tensor | None = None  # each robot's episode step when last pushed

    def __call__(self, s: BezState) -> torch.Tensor:
        error = (s.joint_target - s.joint_pos) / self.scale
        if self.history is None or self.history.shape[0] != s.num_envs:
            self.history = error[:, None].repeat(1, self.steps, 1)
        else:
            # the env observes twice in a step where some robots reset (the step's output, then
            # the reset's): only a robot whose episode step moved on gets a new entry, so a history
            # is one entry per control step however often it is read
            moved = s.episode_step != self.seen_step
            shifted = torch.cat([error[:, None], self.history[:, :-1]], dim=1)
            self.history = torch.where(moved[:, None, None], shifted, self.history)
            fresh = s.episode_step == 0  # a reset robot's history holds its new start only
            self.history = torch.where(fresh[:, None, None], error[:, None].expand_as(self.history), self.history)
        self.seen_step = s.episode_step.clone()
        return self.history.flatten(1)


@observation
def physics(s: BezState) -> torch.Tensor:
    """This episode's randomised physics factors (friction, contact time, servo torque...), in the
    randomisation config's order; privileged, for the critic: the robot cannot measure them."""
    values = s.extras.get("randomization")
    if not values:
        raise ValueError("the observation term physics reads the randomised factors, and randomization is off; "
                         "choose a randomization (e.g. randomization=ground_and_servos) or drop the term")
    return torch.cat(list(values.values()), dim=-1)


# How each term's value reflects when the robot and its world mirror left-right (the rules of
# bezlab.robot.symmetry), for the symmetry loss (algo.symmetry_coef). A new term adds its line.
MIRROR_RULES = {
    "joint_pos": "joints", "joint_vel": "joints", "last_action": "joints",
    "ang_vel": "pseudovector", "imu_accel": "vector", "lin_vel": "vector", "projected_gravity": "vector",
    "goal_dir": "planar", "ball_pos": "planar", "foot_contacts": "feet", "servo_error_history": "joints",
}


def mirror_rule(name: str) -> str:
    """The mirror rule of observation term `name`, or a ValueError saying where to add one."""
    if name not in MIRROR_RULES:
        raise ValueError(f"observation term {name!r} has no mirror rule; the symmetry loss needs one "
                         f"(bezlab.envs.terms.observations.MIRROR_RULES; terms with one: {sorted(MIRROR_RULES)})")
    return MIRROR_RULES[name]
