"""Events: what is done to robots when they reset or every so often, named in config like terms:

    task:
      events:
        reference_state: {mode: reset, clips: [jump], share: 0.5}   # AMP's reference-state init
        push: {mode: interval, interval_s: [2.0, 4.0], speed: 0.3}  # a shove every 2-4 s
        next_goal: {mode: step, distance: 0.1}                      # checked every control step

A reset event is `(env, ids, start, gen, *, <params>)`: it may edit `start` (the `ResetStart` of
the robots `ids`: their qpos and qvel, tensors [n, nq] / [n, nv] in the physics' dtype on its
device, before the physics takes them;
the feet are then put on the floor). An interval event is `(env, ids, gen, *, <params>)` on the
robots whose timer ran out this control step (mode step: every robot, every control step); each
robot draws its next interval uniformly from `interval_s`. Like terms, an event may be a class (built with its params) when it keeps state.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch

from bezlab.envs.state import quat_rotate, quat_rotate_inverse
from bezlab.envs.terms.registry import Registry, config_number
from bezlab.robot.rotations import quat_multiply

EVENTS = Registry("event", keyword_only=True)  # params after `*`
event = EVENTS.register
MODES = ("reset", "interval", "step")


@dataclass
class ResetStart:
    """The state reset robots start from; reset events edit it in place."""

    qpos: torch.Tensor  # [n, nq]
    qvel: torch.Tensor  # [n, nv]
    yaw: torch.Tensor   # [n] the heading each robot was given, rad


class Events:
    """The configured events of an env: `reset(...)` inside its reset, `step(...)` after each control step."""

    def __init__(self, cfg, num_envs: int, control_dt: float, device: torch.device | str = "cpu"):
        self.on_reset, self.on_interval = [], []
        for name, p in (cfg or {}).items():
            if p is None:  # `task.events.<name>=null` switches it off
                continue
            p = dict(p)
            mode = p.pop("mode", None)
            if mode not in MODES:
                raise ValueError(f"task.events.{name}.mode must be one of {list(MODES)}, got {mode!r}")
            if mode == "step":  # every control step: an interval event whose timer is always due
                self.on_interval.append([EVENTS.bind(name, p, "task.events"), 1.0, 1.0,
                                         torch.zeros(num_envs, device=device)])
            elif mode == "interval":
                span = p.pop("interval_s", None)
                if span is None or len(span) != 2 or not 0 < float(span[0]) <= float(span[1]):
                    raise ValueError(f"task.events.{name}.interval_s must be [low, high] seconds with "
                                     f"0 < low <= high, got {span!r}")
                low, high = (config_number(v, f"task.events.{name}.interval_s") / control_dt for v in span)
                self.on_interval.append([EVENTS.bind(name, p, "task.events"), low, high,
                                         torch.zeros(num_envs, device=device)])  # steps left until each robot's next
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
            left[ids] = low + (high - low) * torch.rand(len(ids), generator=gen, device=gen.device)

    def step(self, env, gen: torch.Generator) -> None:
        for term, low, high, left in self.on_interval:
            left -= 1
            due = (left <= 0).nonzero().squeeze(-1)
            if len(due):
                term.fn(env, due, gen, **term.params)
                left[due] = low + (high - low) * torch.rand(len(due), generator=gen, device=gen.device)


@event
def push(env, ids: torch.Tensor, gen: torch.Generator, *, speed: float = 0.3) -> None:
    """Add a horizontal velocity of `speed` m/s in a random direction to the torso (a shove)."""
    angle = 2 * math.pi * torch.rand(len(ids), generator=gen, device=gen.device).to(env.sim.dtype)
    env.sim.push(ids, speed * torch.stack([torch.cos(angle), torch.sin(angle)], -1))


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
    the robot's own heading; the robot keeps its own place on the floor. Each chosen robot draws a
    clip, then a frame of it, uniformly."""

    FIELDS = ("root_pos", "root_quat", "root_lin_vel", "root_ang_vel", "joint_pos", "joint_vel")

    def __init__(self, clips: list[str] = ("walk",), share: float = 1.0):
        from bezlab.motion.clip import load_clip

        if not 0.0 <= share <= 1.0:
            raise ValueError(f"task.events.reference_state.share must be in [0, 1], got {share}")
        self.clips = [load_clip(c, check=True) for c in clips]
        self.share = share
        self._frames = None  # every clip's frames in one table per field, on the env's device

    def _table(self, device) -> dict:
        if self._frames is None:
            self._frames = {k: torch.cat([torch.as_tensor(getattr(c, k), dtype=torch.float64)
                                          for c in self.clips]).to(device) for k in self.FIELDS}
            lengths = torch.tensor([len(c.joint_pos) for c in self.clips], device=device)
            self._frames["length"], self._frames["first"] = lengths, torch.cumsum(lengths, 0) - lengths
        return self._frames

    def __call__(self, env, ids: torch.Tensor, start: ResetStart, gen: torch.Generator) -> None:
        on = dict(generator=gen, device=gen.device)
        chosen = (torch.rand(len(ids), **on) < self.share).nonzero().squeeze(-1)
        n = len(chosen)
        if n == 0:
            return
        t, sim = self._table(start.qpos.device), env.sim
        clip = torch.randint(len(self.clips), (n,), **on)
        f = t["first"][clip] + (torch.rand(n, **on) * t["length"][clip]).long().clamp(max=t["length"][clip] - 1)
        half = start.yaw[chosen].double()[:, None] / 2
        zero = torch.zeros_like(half)
        turn = torch.cat([torch.cos(half), zero, zero, torch.sin(half)], -1)  # about z, (w, x, y, z)
        quat = quat_multiply(turn, t["root_quat"][f])
        r, d, dt = sim.root_qpos, sim.root_dof, start.qpos.dtype
        rows = chosen[:, None]
        start.qpos[chosen, r + 2] = t["root_pos"][f, 2].to(dt)
        start.qpos[rows, r + 3 + torch.arange(4, device=f.device)] = quat.to(dt)
        joints = torch.minimum(torch.maximum(t["joint_pos"][f], env.lower.double()), env.upper.double())
        start.qpos[rows, sim.idx.joint_qpos] = joints.to(dt)
        lin_world = quat_rotate(turn, t["root_lin_vel"][f])
        ang_body = quat_rotate_inverse(quat, quat_rotate(turn, t["root_ang_vel"][f]))
        start.qvel[rows, d + torch.arange(6, device=f.device)] = torch.cat([lin_world, ang_body], -1).to(dt)
        start.qvel[rows, sim.idx.joint_dof] = t["joint_vel"][f].to(dt)
