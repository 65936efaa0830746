"""Events: what is done to robots when they reset or every so often, named in config like terms:

    task:
      events:
        reference_state: {mode: reset, clips: [jump], share: 0.5}   # AMP's reference-state init
        push: {mode: interval, interval_s: [2.0, 4.0], speed: 0.3}  # a shove every 2-4 s
        next_goal: {mode: step, distance: 0.1}                      # checked every control step

A reset event is `(env, ids, start, gen, *, <params>)`: it may edit `start` (the `ResetStart` of
the robots `ids`: their qpos and qvel, numpy [n, nq] / [n, nv], before the physics takes them;
the feet are then put on the floor). An interval event is `(env, ids, gen, *, <params>)` on the
robots whose timer ran out this control step (mode step: every robot, every control step); each
robot draws its next interval uniformly from `interval_s`. Like terms, an event may be a class (built with its params) when it keeps state.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from bezlab.envs.terms.registry import Registry, config_number
from bezlab.robot.rotations import quat_to_mat

EVENTS = Registry("event", keyword_only=True)  # params after `*`
event = EVENTS.register
MODES = ("reset", "interval", "step")


@dataclass
class ResetStart:
    """The state reset robots start from; reset events edit it in place."""

    qpos: np.ndarray  # [n, nq]
    qvel: np.ndarray  # [n, nv]
    yaw: np.ndarray   # [n] the heading each robot was given, rad


class Events:
    """The configured events of an env: `reset(...)` inside its reset, `step(...)` after each control step."""

    def __init__(self, cfg, num_envs: int, control_dt: float):
        self.on_reset, self.on_interval = [], []
        for name, p in (cfg or {}).items():
            if p is None:  # `task.events.<name>=null` switches it off
                continue
            p = dict(p)
            mode = p.pop("mode", None)
            if mode not in MODES:
                raise ValueError(f"task.events.{name}.mode must be one of {list(MODES)}, got {mode!r}")
            if mode == "step":  # every control step: an interval event whose timer is always due
                self.on_interval.append([EVENTS.bind(name, p, "task.events"), 1.0, 1.0, torch.zeros(num_envs)])
            elif mode == "interval":
                span = p.pop("interval_s", None)
                if span is None or len(span) != 2 or not 0 < float(span[0]) <= float(span[1]):
                    raise ValueError(f"task.events.{name}.interval_s must be [low, high] seconds with "
                                     f"0 < low <= high, got {span!r}")
                low, high = (config_number(v, f"task.events.{name}.interval_s") / control_dt for v in span)
                self.on_interval.append([EVENTS.bind(name, p, "task.events"), low, high,
                                         torch.zeros(num_envs)])  # steps left until each robot's next
            else:
                self.on_reset.append(EVENTS.bind(name, p, "task.events"))

    def check(self, env) -> None:
        """Let each event that has a `check(env)` refuse the env it was configured on, before any step."""
        for term in self.on_reset + [entry[0] for entry in self.on_interval]:
            if hasattr(term.fn, "check"):
                term.fn.check(env)

    def reset(self, env, ids: torch.Tensor, start: ResetStart, gen: torch.Generator) -> None:
        for term in self.on_reset:
            term.fn(env, ids, start, gen, **term.params)
        for _, low, high, left in self.on_interval:  # a new episode draws a new first interval
            left[ids] = low + (high - low) * torch.rand(len(ids), generator=gen)

    def step(self, env, gen: torch.Generator) -> None:
        for term, low, high, left in self.on_interval:
            left -= 1
            due = (left <= 0).nonzero().squeeze(-1)
            if len(due):
                term.fn(env, due, gen, **term.params)
                left[due] = low + (high - low) * torch.rand(len(due), generator=gen)


@event
def push(env, ids: torch.Tensor, gen: torch.Generator, *, speed: float = 0.3) -> None:
    """Add a horizontal velocity of `speed` m/s in a random direction to the torso (a shove)."""
    angle = 2 * np.pi * torch.rand(len(ids), generator=gen).double().numpy()
    env.sim.push(ids.numpy(), speed * np.stack([np.cos(angle), np.sin(angle)], -1))


@event
class next_goal:
    """Robots within `distance` m of their goal get a new random one around where they stand (mode
    step, with the goal_reached termination off: goals become commands, so walking fast pays all
    episode instead of the episode ending at the first goal)."""

    def __init__(self, distance: float = 0.1):
        self.distance = distance

    def check(self, env) -> None:
        if not hasattr(env.task, "next_goals"):
            raise ValueError(f"task.events.next_goal needs a task that draws goals (walk), "
                             f"not {type(env.task).__name__}")

    def __call__(self, env, ids: torch.Tensor, gen: torch.Generator) -> None:
        torso = env.state.torso_pos[ids, :2]  # where the last control step left them
        near = (env.task.goal_xy[ids] - torso).norm(dim=-1) < self.distance
        if near.any():
            env.task.next_goals(ids[near], torso[near], gen)


@event
class reference_state:
    """Start a `share` of the reset robots in a random frame of the clips (AMP's reference-state
    initialisation): its joint angles and speeds, the root's height, tilt and velocity, turned to
    the robot's own heading; the robot keeps its own place on the floor."""

    def __init__(self, clips: list[str] = ("walk",), share: float = 1.0):
        from bezlab.motion.clip import load_clip

        if not 0.0 <= share <= 1.0:
            raise ValueError(f"task.events.reference_state.share must be in [0, 1], got {share}")
        self.clips = [load_clip(c, check=True) for c in clips]
        self.share = share

    def __call__(self, env, ids: torch.Tensor, start: ResetStart, gen: torch.Generator) -> None:
        chosen = (torch.rand(len(ids), generator=gen) < self.share).nonzero().squeeze(-1).numpy()
        sim = env.sim
        for i in chosen:
            clip = self.clips[int(torch.randint(len(self.clips), (1,), generator=gen))]
            f = int(torch.randint(len(clip.joint_pos), (1,), generator=gen))
            yaw = start.yaw[i]
            turn = np.array([np.cos(yaw / 2), 0.0, 0.0, np.sin(yaw / 2)])  # about z, (w, x, y, z)
            quat = quat_multiply(turn, clip.root_quat[f])
            rot = quat_to_mat(quat)
            r, d = sim.root_qpos, sim.root_dof
            start.qpos[i, r + 2] = clip.root_pos[f, 2]
            start.qpos[i, r + 3:r + 7] = quat
            start.qpos[i, sim.joint_qpos] = np.clip(clip.joint_pos[f], sim.lower, sim.upper)
            start.qvel[i, d:d + 3] = quat_to_mat(turn) @ clip.root_lin_vel[f]          # world frame
            start.qvel[i, d + 3:d + 6] = rot.T @ (quat_to_mat(turn) @ clip.root_ang_vel[f])  # body frame
            start.qvel[i, sim.joint_dof] = clip.joint_vel[f]


def quat_multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product of (w, x, y, z) quaternions."""
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])
