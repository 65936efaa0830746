"""Running observation normalisation that lives inside the policy.

The statistics are buffers of the actor, so they are saved with its weights, reach multi-process
collectors with every weight update, and export with the network (ONNX) - unlike an env
transform, whose state would travel separately. Updated by the training loop from each batch.
"""

from __future__ import annotations

import torch
from torch import nn


class RunningNorm(nn.Module):
    """(x - mean) / sqrt(var + eps), clipped to ±clip (rl_games: eps 1e-5, clip 5)."""

    def __init__(self, size: int, eps: float = 1e-5, clip: float = 5.0):
        super().__init__()
        self.eps, self.clip = eps, clip
        self.register_buffer("mean", torch.zeros(size))
        self.register_buffer("var", torch.ones(size))
        self.register_buffer("count", torch.zeros((), dtype=torch.float64))

    @torch.no_grad()
    def update(self, x: torch.Tensor) -> None:
        """Merge the statistics of a batch x [..., size] (parallel Welford / Chan et al.)."""
        x = x.reshape(-1, x.shape[-1]).to(self.mean.dtype)
        n = x.shape[0]
        if n == 0:
            return
        mean, var = x.mean(0), x.var(0, unbiased=False)
        total = self.count + n
        delta = mean - self.mean
        w = float(n / total)
        new_mean = self.mean + delta * w
        m2 = self.var * float(self.count) + var * n + delta**2 * float(self.count) * w
        self.mean.copy_(new_mean)
        self.var.copy_(m2 / float(total))
        self.count.copy_(total)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return ((x - self.mean) / torch.sqrt(self.var + self.eps)).clamp(-self.clip, self.clip)
