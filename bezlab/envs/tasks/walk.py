"""Walk to a goal: fixed straight ahead, or random in a box around the start (thesis §Walk)."""

from __future__ import annotations

import torch

from bezlab.envs.tasks.base import Task

GOAL_MODES = ("fixed", "random")


class WalkTask(Task):
    """Goal mode `fixed`: `distance` m straight ahead. `random`: uniform in a `box` x `box` m
    square centred on the start, at least `min_distance` m away."""

    params = ("goal_mode", "distance", "box", "min_distance")

    def __init__(self, cfg):
        super().__init__(cfg)
        self.set_param("goal_mode", self.goal_mode)  # validates it

    @property
    def goal_mode(self) -> str:
        return self.cfg.get("goal_mode", "fixed")

    def set_param(self, key, value):
        if key == "goal_mode" and value not in GOAL_MODES:
            raise ValueError(f"task.params.goal_mode must be one of {list(GOAL_MODES)}, got {value!r}")
        super().set_param(key, value)

    def reset(self, env, ids, gen):
        n = len(ids)
        start, heading = env.start_xy[ids], env.start_heading[ids]
        if self.goal_mode == "fixed":
            d = float(self.cfg.get("distance", 2.0))
            offset = torch.stack([torch.cos(heading), torch.sin(heading)], -1) * d
        else:
            half = float(self.cfg.get("box", 2.0)) / 2
            offset = (torch.rand(n, 2, generator=gen) * 2 - 1) * half
            r = offset.norm(dim=-1, keepdim=True)
            min_d = float(self.cfg.get("min_distance", 0.3))
            offset = torch.where(r < min_d, offset / r.clamp_min(1e-6) * min_d, offset)
        env.goal_xy[ids] = start + offset
