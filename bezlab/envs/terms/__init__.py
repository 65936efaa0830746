"""Observation, reward and termination terms, each a small named function."""

from bezlab.envs.terms.observations import OBSERVATIONS
from bezlab.envs.terms.rewards import REWARDS
from bezlab.envs.terms.terminations import TERMINATIONS
from bezlab.envs.terms import kick as _kick  # noqa: E402,F401  (registers the kick terms)

__all__ = ["OBSERVATIONS", "REWARDS", "TERMINATIONS"]
