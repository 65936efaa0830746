"""Kick terms: the thesis's kick reward, the penalties its 33 experiments switch on and off, and
the ball-angle bounds. Every term reads the ball (`s.ball_pos`, `s.ball_vel`, `s.ball_start_xy`)
and the ball's goal (`s.goal_xy`); the env sets them when the task has a ball.

Readings of the vague entries of the thesis's "Kicking Motion Experiments" table, checked
against the team's Isaac Gym kick code (2022) where it shows them:
- ground: the foot-contact sum, +1 per touching sole corner and -1 per lifted one (8 corners:
  8 standing flat, -8 in the air); the table's "0.01 * ground" is its weight.
- after the kick: "the ball has moved more than `distance` m from where it started" (the
  table's "linear velocity after 0.1 m"; the team's code switched terms at 0.3 m).
- win ("100 - (100 - time)"): on reaching the goal area the ball earns `bonus` times the part of
  the episode still left, bonus * (1 - t / T): 100 at once, nothing at the time limit.
- death: `scale` on every step the torso is below the fall height (weight -1): the table's
  "fall punishment 1 => 2.5" and "10 * death scale" are death.scale = 2.5 and 10. The team's
  code *replaced* the step's reward by -1 on every failed reset (fall, robot or ball out of
  bound); here penalties add, and the out-of-bound ones are the ball_out_of_bound and too_far
  rewards (weight -1 each to match).
- bounds: see BOUNDS below. "checkpoint" (experiment 22) is read two ways, both available: the
  distance-based bound's `checkpoint` (past it the ball is no longer checked), and, as the
  thesis's curriculum goes, a warm start from the parent experiment (bezlab-train init_from=).
"""

from __future__ import annotations

import math

import torch

from bezlab.envs.state import BezState
from bezlab.envs.terms.rewards import reward
from bezlab.envs.terms.terminations import termination


# ---------------------------------------------------------------- geometry
def ball_travel(s: BezState) -> torch.Tensor:
    """How far the ball has moved from its start in the floor plane (m), [N]."""
    return (s.ball_pos[:, :2] - s.ball_start_xy).norm(dim=-1)


def kicked(s: BezState, distance: float) -> torch.Tensor:
    """The ball has moved more than `distance` m from its start (the kick has happened), [N]."""
    return ball_travel(s) > distance


def _wrap(a: torch.Tensor) -> torch.Tensor:
    return torch.atan2(torch.sin(a), torch.cos(a))


def _angle(a: torch.Tensor, b: torch.Tensor) -> torch.Tensor:
    """Unsigned angle between 2-D vectors a and b [N, 2] (rad, in [0, pi])."""
    cross = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    return torch.atan2(cross.abs(), (a * b).sum(-1))


def bearing_change(start: torch.Tensor, ball: torch.Tensor, goal: torch.Tensor) -> torch.Tensor:
    """How much the goal's bearing seen from the ball has turned since the ball's start (rad):
    0 while the ball stays on the line from its start to the goal. The team's code's angle."""
    b0 = torch.atan2(goal[:, 1] - start[:, 1], goal[:, 0] - start[:, 0])
    b = torch.atan2(goal[:, 1] - ball[:, 1], goal[:, 0] - ball[:, 0])
    return _wrap(b - b0).abs()


def direction_error(start: torch.Tensor, ball: torch.Tensor, goal: torch.Tensor) -> torch.Tensor:
    """Angle between the ball's displacement (ball - start) and the goal vector (goal - start)
    (rad, in [0, pi]); 0 for a ball that has not moved."""
    return _angle(ball - start, goal - start)


# ---------------------------------------------------------------- ball-angle bounds
# Each: (ball start, ball now, goal [N, 2], bound (rad), ...) -> out of bound, bool [N].
# The ball counts as in bound until it has moved `min_travel` m (its direction is undefined).

def fixed_bound(start, ball, goal, bound: float, min_travel: float = 0.02, **_) -> torch.Tensor:
    """Fixed: the goal's bearing from the ball has turned more than a constant `bound` (rad)."""
    moved = (ball - start).norm(dim=-1) > min_travel
    return moved & (bearing_change(start, ball, goal) > bound)


def vector_bound(start, ball, goal, bound: float, min_travel: float = 0.02, **_) -> torch.Tensor:
    """Vector: the ball's displacement points more than `bound` (rad) away from the goal vector."""
    moved = (ball - start).norm(dim=-1) > min_travel
    return moved & (direction_error(start, ball, goal) > bound)


def distance_bound(start, ball, goal, bound: float, width: float = 0.1, checkpoint: float | None = None,
                   min_travel: float = 0.02, **_) -> torch.Tensor:
    """Distance: the allowed angle max(bound, atan(width / d)) shrinks as the ball travels d m
    (a corridor `width` m either side of the goal line, never narrower than `bound` rad); once the
    ball is past the `checkpoint` (m from its start, in bound to get there) it is no longer checked."""
    d = (ball - start).norm(dim=-1)
    allowed = torch.atan2(torch.full_like(d, float(width)), d).clamp(min=float(bound))
    out = (d > min_travel) & (direction_error(start, ball, goal) > allowed)
    return out if checkpoint is None else out & (d < checkpoint)


def variable_bound(start, ball, goal, bound: float, min_travel: float = 0.02, **_) -> torch.Tensor:
    """Variable: the vector bound with a `bound` that changes while training: KickTask writes
    task.params.bound (a curriculum schedule sets it) into every term in this mode."""
    return vector_bound(start, ball, goal, bound, min_travel)


BOUNDS = {"fixed": fixed_bound, "vector": vector_bound, "distance": distance_bound,
          "variable": variable_bound}


def out_of_bound(s: BezState, mode: str, bound: float, width: float, checkpoint: float | None,
                 min_travel: float) -> torch.Tensor:
    if mode not in BOUNDS:
        raise ValueError(f"ball bound mode must be one of {list(BOUNDS)}, got {mode!r}")
    return BOUNDS[mode](s.ball_start_xy, s.ball_pos[:, :2], s.goal_xy, bound=bound, width=width,
                        checkpoint=checkpoint, min_travel=min_travel)


# ---------------------------------------------------------------- rewards
@reward
def velocity_to_ball(s: BezState, max_speed: float | None = None, until_kicked: float | None = None) -> torch.Tensor:
    """VelocityForwardReward toward the ball: unit(ball - robot) . torso v_xy (m/s), capped at
    `max_speed`; with `until_kicked`, 0 once the ball has moved that far (no chasing it after the kick)."""
    to_ball = s.ball_pos[:, :2] - s.torso_pos[:, :2]
    v = (to_ball * s.lin_vel_world[:, :2]).sum(-1) / to_ball.norm(dim=-1).clamp_min(1e-6)
    v = v if max_speed is None else v.clamp(max=max_speed)
    return v if until_kicked is None else torch.where(kicked(s, until_kicked), 0.0, v)


@reward
def ball_velocity_forward(s: BezState, max_speed: float | None = None, min_speed: float | None = None,
                          from_start: bool = False) -> torch.Tensor:
    """BallVelocityForwardReward: unit(goal - ball) . ball v_xy (m/s), clamped to [`min_speed`,
    `max_speed`]; `from_start`: along the line from the ball's start to the goal instead. Without
    the ball-in-goal termination, unit(goal - ball) flips once the ball rolls past the goal, and
    falling at that moment pays: `min_speed: 0` (or `from_start`, which also stops rewarding aim)
    removes that."""
    to_goal = s.goal_xy - (s.ball_start_xy if from_start else s.ball_pos[:, :2])
    v = (to_goal * s.ball_vel[:, :2]).sum(-1) / to_goal.norm(dim=-1).clamp_min(1e-6)
    return v if min_speed is None and max_speed is None else v.clamp(min=min_speed, max=max_speed)


@reward
def ground(s: BezState) -> torch.Tensor:
    """Foot-contact sum: +1 per sole corner on the floor, -1 per lifted one (-8..8); weight it positive."""
    return s.foot_contact.sum(-1)


@reward
def height_after_kick(s: BezState, target: float = 0.325, distance: float = 0.1) -> torch.Tensor:
    """|torso height - target| (m) once the ball has moved `distance` m; weight it negative."""
    return torch.where(kicked(s, distance), (s.torso_pos[:, 2] - target).abs(), 0.0)


@reward
def velocity_after_kick(s: BezState, distance: float = 0.1, angular: bool = False) -> torch.Tensor:
    """Torso speed |v| (m/s; `angular`: |(v, omega)|) once the ball has moved `distance` m; weight it negative."""
    v = s.lin_vel_world
    speed = torch.cat([v, s.ang_vel], -1).norm(dim=-1) if angular else v.norm(dim=-1)
    return torch.where(kicked(s, distance), speed, 0.0)


@reward
def posture_after_kick(s: BezState, distance: float = 0.1) -> torch.Tensor:
    """|joints - ready pose| (rad, L2) once the ball has moved `distance` m; weight it negative."""
    dev = (s.joint_pos - s.extras["ready_pose"]).norm(dim=-1)
    return torch.where(kicked(s, distance), dev, 0.0)


@reward
def win(s: BezState, radius: float = 0.1, bonus: float = 100.0, episode_length_s: float = 15.0,
        time_scaled: bool = True) -> torch.Tensor:
    """Ball within `radius` m of the goal: bonus * (1 - t / episode_length_s) (or flat `bonus`)."""
    inside = (s.ball_pos[:, :2] - s.goal_xy).norm(dim=-1) < radius
    left = (1 - s.episode_step.float() * s.dt / episode_length_s).clamp(0, 1) if time_scaled else 1.0
    return torch.where(inside, bonus * left, 0.0)


@reward
def death(s: BezState, height: float = 0.275, scale: float = 1.0) -> torch.Tensor:
    """`scale` while the torso is below `height` (fallen); weight it -1 (fall punishment = scale)."""
    return torch.where(s.torso_pos[:, 2] < height, float(scale), 0.0)


@reward
def ball_out_of_bound(s: BezState, mode: str = "vector", bound: float = math.pi / 2, width: float = 0.1,
                      checkpoint: float | None = None, min_travel: float = 0.02) -> torch.Tensor:
    """1 while the ball is out of its angle bound (BOUNDS[mode]); weight it negative."""
    return out_of_bound(s, mode, bound, width, checkpoint, min_travel).float()


@reward
def too_far(s: BezState, distance: float = 0.5) -> torch.Tensor:
    """1 while the torso is more than `distance` m from its start; weight it negative."""
    return ((s.torso_pos[:, :2] - s.start_xy).norm(dim=-1) > distance).float()


@reward
def dof_velocity(s: BezState) -> torch.Tensor:
    """|joint velocities| (rad/s, L2); weight it negative (the table's "dof velocity")."""
    return s.joint_vel.norm(dim=-1)


# ---------------------------------------------------------------- terminations
@termination
def ball_out_of_bound(s: BezState, mode: str = "vector", bound: float = math.pi / 2,  # noqa: F811
                      width: float = 0.1, checkpoint: float | None = None,
                      min_travel: float = 0.02) -> torch.Tensor:
    """The ball's heading from its start is out of its angle bound (BOUNDS[mode])."""
    return out_of_bound(s, mode, bound, width, checkpoint, min_travel)


@termination
def ball_in_goal(s: BezState, radius: float = 0.1) -> torch.Tensor:
    """The ball is within `radius` m of the goal in the floor plane."""
    return (s.ball_pos[:, :2] - s.goal_xy).norm(dim=-1) < radius


# Terms that take a `mode` and `bound`: KickTask writes task.params.bound into those in "variable" mode.
BOUND_TERMS = ("ball_out_of_bound",)
