"""Kick a ball to a goal area (thesis §Kick): the ball spawns in front of Bez, the goal lies at
`goal` (m, in the robot's start frame: x ahead, y left) from the start."""

from __future__ import annotations

import weakref

import torch

from bezlab.envs.tasks.base import Task
from bezlab.envs.terms.kick import BOUND_TERMS
from bezlab.envs.terms.registry import Term


class KickTask(Task):
    """Ball centre `ball_distance` m straight ahead of the torso (the team's Isaac Gym code:
    0.175 m) and `ball_lateral` m to the left (negative: in front of the right foot), plus a
    uniform lateral offset in [-ball_noise, ball_noise]; goal area of radius `goal_radius` m
    around `goal` (default (1, 0), the thesis's). `bound` (rad) is the ball-angle bound of every
    kick term in `mode: variable`: a curriculum changes it while training (set_param)."""

    uses_ball = True
    params = ("ball_distance", "ball_lateral", "ball_noise", "goal", "goal_radius", "bound")
    DEFAULTS = {"ball_distance": 0.175, "ball_lateral": 0.0, "ball_noise": 0.0, "goal": (1.0, 0.0),
                "goal_radius": 0.1}

    def __init__(self, cfg):
        super().__init__(cfg)
        self._env = None
        for key, value in list(self.cfg.items()):
            self.set_param(key, value)  # validates

    def get(self, key: str):
        return self.cfg.get(key, self.DEFAULTS.get(key))

    def set_param(self, key, value):
        if key == "goal":
            value = [float(x) for x in value]
            if len(value) != 2:
                raise ValueError(f"task.params.goal must be [x, y] (m), got {value}")
        elif key in ("ball_distance", "goal_radius", "bound"):
            if not float(value) > 0:
                raise ValueError(f"task.params.{key} must be positive, got {value}")
            value = float(value)
        elif key == "ball_noise" and not float(value) >= 0:
            raise ValueError(f"task.params.ball_noise must be >= 0, got {value}")
        super().set_param(key, value)
        if key == "bound":
            self._push_bound()

    def _push_bound(self) -> None:
        """Write task.params.bound into the env's bound terms in `variable` mode."""
        env = self._env() if self._env is not None else None
        if env is None or self.cfg.get("bound") is None:
            return
        bound = float(self.cfg["bound"])
        for terms in (env.reward_terms, env.term_terms):
            for i, t in enumerate(terms):
                if t.name in BOUND_TERMS and t.params.get("mode") == "variable" and t.params.get("bound") != bound:
                    terms[i] = Term(t.name, t.fn, {**t.params, "bound": bound})

    def reset(self, env, ids, gen):
        if self._env is None or self._env() is not env:
            self._env = weakref.ref(env)
        self._push_bound()  # a bound written straight into task.cfg takes effect at the next reset
        n = len(ids)
        start, heading = env.start_xy[ids], env.start_heading[ids]
        fwd = torch.stack([torch.cos(heading), torch.sin(heading)], -1)
        left = torch.stack([-torch.sin(heading), torch.cos(heading)], -1)
        lateral = torch.full((n,), float(self.get("ball_lateral")), device=gen.device)
        noise = float(self.get("ball_noise"))
        if noise > 0:
            lateral = lateral + (torch.rand(n, generator=gen, device=gen.device) * 2 - 1) * noise
        self.ball_start_xy[ids] = start + fwd * float(self.get("ball_distance")) + left * lateral[:, None]
        gx, gy = (float(x) for x in self.get("goal"))
        self.goal_xy[ids] = start + fwd * gx + left * gy

    @property
    def goal_radius(self) -> float:
        return float(self.get("goal_radius"))
