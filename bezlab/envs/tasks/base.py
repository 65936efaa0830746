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

    def set_param(self, key: str, value) -> None:
        """Change a param at run time (a curriculum stage or schedule); subclasses validate."""
        self.cfg[key] = value

    def reset(self, env, ids: torch.Tensor, gen: torch.Generator) -> None:
        """Place goals (and balls) for robots `ids`; env.start_xy and heading are already set."""
        raise NotImplementedError
