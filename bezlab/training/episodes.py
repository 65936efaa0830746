"""Episode sums of the reward and of every reward term, from collected batches [N, T]."""

from __future__ import annotations

import torch
from tensordict import TensorDictBase


class EpisodeTracker:
    """Keeps each robot's running sums across batches and reports the episodes that ended."""

    def __init__(self, num_envs: int, term_names: list[str], termination_names: list[str] = (),
                 device: torch.device | str = "cpu"):
        self.names = ["return", *term_names]
        self.terminations = list(termination_names)
        self.sums = torch.zeros(num_envs, len(self.names), device=device)  # on the batches' device
        self.lengths = torch.zeros(num_envs, dtype=torch.long, device=device)

    def update(self, batch: TensorDictBase) -> dict[str, float]:
        """Add a batch; return the mean episode sums (and length) of the episodes that ended."""
        nxt = batch["next"]
        values = torch.cat([nxt["reward"]] + [nxt["reward_terms", n] for n in self.names[1:]], -1)
        done = nxt["done"].squeeze(-1)
        if self.terminations:
            fired = torch.cat([nxt["termination_terms", n] for n in self.terminations], -1).float()
        finished, lengths, causes = [], [], []
        for t in range(values.shape[1]):  # T is the horizon: a short loop of vector ops
            self.sums += values[:, t]
            self.lengths += 1
            d = done[:, t]
            if d.any():
                finished.append(self.sums[d].clone())
                lengths.append(self.lengths[d].clone())
                if self.terminations:
                    causes.append(fired[:, t][d])
                self.sums[d] = 0.0
                self.lengths[d] = 0
        if not finished:
            return {}
        ended = torch.cat(finished)
        out = {f"episode/{n}": float(v) for n, v in zip(self.names, ended.mean(0))}
        out["episode/length"] = float(torch.cat(lengths).float().mean())
        out["episode/count"] = len(ended)
        if causes:  # the share of ended episodes each termination term ended
            rates = torch.cat(causes).mean(0)
            out |= {f"episode/term_rate/{n}": float(r) for n, r in zip(self.terminations, rates)}
        return out
