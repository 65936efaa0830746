"""A task decides what the robot is asked to do: where goals (and balls) are at each reset."""

from __future__ import annotations

from collections.abc import Mapping

import torch


class Task:
    """Base task: a goal straight ahead. Subclasses override `reset` and set `uses_ball`."""

    uses_ball = False
    params: tuple[str, ...] = ()  # task-specific config keys, checked at construction

    def __init__(self, cfg: Mapping):
        unknown = set(cfg.get("params", {}) or {}) - set(self.params)
        if unknown:
            raise ValueError(f"task.params has unknown keys {sorted(unknown)}; allowed: {list(self.params)}")
        self.cfg = dict(cfg.get("params", {}) or {})

    def allocate(self, num_envs: int, device: torch.device | str = "cpu") -> None:
        """The task's own per-robot buffers on the env's device, made once by the env (`env.goal_xy`
        and `env.ball_start_xy` read them): goals and ball starts in the floor plane, m. A task
        that keeps more (a heading to hold, a target speed) adds its buffers here."""
        self.goal_xy = torch.zeros(num_envs, 2, device=device)
        self.ball_start_xy = torch.zeros(num_envs, 2, device=device)

    def set_param(self, key: str, value) -> None:
        """Change a param at run time (a curriculum stage or schedule); subclasses validate."""
        self.cfg[key] = value

    def reset(self, env, ids: torch.Tensor, gen: torch.Generator) -> None:
        """Place goals (and balls) for robots `ids` in the task's buffers (`self.goal_xy[ids] = ...`);
        the robots' own start (`env.start_xy`, `env.start_heading`) is already set. Draw on
        the generator's device (`torch.rand(..., generator=gen, device=gen.device)`)."""
        raise NotImplementedError
