"""Termination terms: `(state, **params) -> bool tensor [N]`, listed by name in `task.terminations`.
The time limit is not a term: it truncates, it does not terminate."""

from __future__ import annotations

import torch

from bezlab.envs.state import BezState
from bezlab.envs.terms.registry import Registry

TERMINATIONS = Registry("termination")
termination = TERMINATIONS.register


@termination
def fall(s: BezState, height: float = 0.275) -> torch.Tensor:
    """The torso origin is below `height` (m): Bez has fallen."""
    return s.torso_pos[:, 2] < height


@termination
def goal_reached(s: BezState, distance: float = 0.1) -> torch.Tensor:
    """The torso is within `distance` (m) of the goal in the floor plane."""
    return s.goal_distance < distance


@termination
def too_far(s: BezState, distance: float = 3.0) -> torch.Tensor:
    """The torso has moved more than `distance` (m) from where the episode started."""
    return (s.torso_pos[:, :2] - s.start_xy).norm(dim=-1) > distance
