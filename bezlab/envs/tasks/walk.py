"""Walk to a goal: fixed straight ahead, random in a box around the start (thesis §Walk), or
mixed (each episode one or the other, so a random-goal stage keeps the straight walk)."""

from __future__ import annotations

import torch

from bezlab.envs.tasks.base import Task

GOAL_MODES = ("fixed", "random", "mixed")


class WalkTask(Task):
    """Goal mode `fixed`: `distance` m straight ahead. `random`: uniform in a `box` x `box` m
    square centred on the start, at least `min_distance` m away. `mixed`: fixed with probability
    `fixed_share`, else random, drawn per episode; with `distance_max` set its straight goals lie
    uniformly `distance`-`distance_max` m ahead (starting and walking on both practised), while
    `fixed` (the evaluation's straight attempt) stays at `distance` and ignores it."""

    params = ("goal_mode", "distance", "distance_max", "box", "min_distance", "fixed_share")

    def __init__(self, cfg):
        super().__init__(cfg)
        self.set_param("goal_mode", self.goal_mode)  # validates it
        self.set_param("distance_max", self.cfg.get("distance_max"))

    @property
    def goal_mode(self) -> str:
        return self.cfg.get("goal_mode", "fixed")

    @property
    def distance(self) -> float:
        """How far ahead the straight goal lies (m): the fixed attempt's, the nearest in mixed mode."""
        return float(self.cfg.get("distance", 2.0))

    def set_param(self, key, value):
        if key == "goal_mode" and value not in GOAL_MODES:
            raise ValueError(f"task.params.goal_mode must be one of {list(GOAL_MODES)}, got {value!r}")
        # checked where it is used: the evaluation's fixed attempts move `distance` past it (100 m on)
        if (key == "distance_max" and value is not None and self.goal_mode == "mixed"
                and float(value) < self.distance):
            raise ValueError(f"task.params.distance_max must be null or at least task.params.distance "
                             f"({self.distance}) in goal_mode mixed, got {value}")
        super().set_param(key, value)

    def reset(self, env, ids, gen):
        n = len(ids)
        start, heading = env.start_xy[ids], env.start_heading[ids]
        d = self.distance
        fixed = torch.stack([torch.cos(heading), torch.sin(heading)], -1) * d
        if self.goal_mode == "fixed":
            self.goal_xy[ids] = start + fixed
            return
        offset = self._random_offsets(n, gen)
        if self.goal_mode == "mixed":
            straight = torch.rand(n, 1, generator=gen, device=gen.device) < float(self.cfg.get("fixed_share", 0.5))
            if self.cfg.get("distance_max") is not None:  # each straight goal its own distance ahead
                far = float(self.cfg["distance_max"])
                fixed = fixed * (1 + (far / d - 1) * torch.rand(n, 1, generator=gen, device=gen.device))
            offset = torch.where(straight, fixed, offset)
        self.goal_xy[ids] = start + offset

    def _random_offsets(self, n: int, gen: torch.Generator) -> torch.Tensor:
        """[n, 2] goals uniform in the `box` square around the origin, at least `min_distance` away."""
        half = float(self.cfg.get("box", 2.0)) / 2
        offset = (torch.rand(n, 2, generator=gen, device=gen.device) * 2 - 1) * half
        r = offset.norm(dim=-1, keepdim=True)
        min_d = float(self.cfg.get("min_distance", 0.3))
        return torch.where(r < min_d, offset / r.clamp_min(1e-6) * min_d, offset)

    def next_goals(self, ids: torch.Tensor, origin_xy: torch.Tensor, gen: torch.Generator) -> None:
        """New random goals for robots `ids`, drawn around `origin_xy` [len(ids), 2] (where they stand)."""
        self.goal_xy[ids] = origin_xy + self._random_offsets(len(ids), gen)
