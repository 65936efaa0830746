"""Jump: no task of its own. The reward is AMP's style reward against the jump clip (algo=amp);
the goal marker sits straight ahead only so that `goal_dir` stays defined."""

from __future__ import annotations

import torch

from bezlab.envs.tasks.base import Task


class JumpTask(Task):
    params = ("goal_distance",)

    def reset(self, env, ids, gen):
        heading = env.start_heading[ids]
        d = float(self.cfg.get("goal_distance", 1.0))
        self.goal_xy[ids] = env.start_xy[ids] + d * torch.stack([torch.cos(heading), torch.sin(heading)], -1)
