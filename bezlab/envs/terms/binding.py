"""From a task config to bound terms: the one place that reads `task.observations`,
`task.critic_observations`, `task.rewards` and `task.terminations`, checks each entry and binds
it by name (`Registry.bind`). `null` switches a term off; a reward at weight 0 is left out
(it costs nothing) unless `task.keep_rewards` names it, because a curriculum switches it on."""

from __future__ import annotations

from collections.abc import Mapping

from bezlab.envs.terms import OBSERVATIONS, REWARDS, TERMINATIONS
from bezlab.envs.terms.registry import config_number


def params(cfg: Mapping | None, field: str) -> dict:
    """A term's params as a dict (None: none); anything but a mapping is an error naming `field`."""
    if cfg is not None and not isinstance(cfg, Mapping):
        raise ValueError(f"{field} must be a mapping of parameters, got {cfg!r}")
    return {} if cfg is None else dict(cfg)


def observations(task_cfg: Mapping) -> tuple[list, list[float]]:
    """The policy's observation terms, in config order, and each one's Gaussian noise std."""
    obs_cfg = task_cfg.get("observations") or {}
    if not obs_cfg:
        raise ValueError(f"task.observations is empty; available terms: {sorted(OBSERVATIONS)}")
    terms, noise = [], []
    for name, p in obs_cfg.items():
        if p is None:  # `task.observations.<term>=null` switches a term off (ablations)
            continue
        p = params(p, f"task.observations.{name}")
        noise.append(config_number(p.pop("noise", 0.0), f"task.observations.{name}.noise"))
        terms.append(OBSERVATIONS.bind(name, p, "task.observations"))
    if not terms:
        raise ValueError(f"task.observations switches every term off; available terms: {sorted(OBSERVATIONS)}")
    return terms, noise


def critic_observations(task_cfg: Mapping) -> list:
    """The critic's group: privileged terms (true velocity, contacts...) it reads beside the
    policy's observation, noiseless; the policy never sees them."""
    return [OBSERVATIONS.bind(name, params(p, f"task.critic_observations.{name}"), "task.critic_observations")
            for name, p in (task_cfg.get("critic_observations") or {}).items() if p is not None]


def rewards(task_cfg: Mapping) -> tuple[list, list[float]]:
    """The reward terms that are computed and their weights (zero-weight terms left out unless kept)."""
    keep = set(task_cfg.get("keep_rewards") or [])
    unknown = keep - set(task_cfg.get("rewards") or {})
    if unknown:
        raise ValueError(f"task.keep_rewards names {sorted(unknown)}, not in task.rewards")
    terms, weights = [], []
    for name, p in (task_cfg.get("rewards") or {}).items():
        p = params(p, f"task.rewards.{name}")
        if "weight" not in p:
            raise ValueError(f"task.rewards.{name} needs a weight")
        weight = config_number(p.pop("weight"), f"task.rewards.{name}.weight")
        term = REWARDS.bind(name, p, "task.rewards")  # bound even at weight 0: a bad param is an error
        if weight != 0.0 or name in keep:
            terms.append(term)
            weights.append(weight)
    return terms, weights


def terminations(task_cfg: Mapping) -> tuple[list, list[bool]]:
    """The termination terms and, for each, whether it is a time-out. A time-out ends the episode
    as the time limit does (truncated: the value is bootstrapped past it), Isaac Lab's
    convention: reaching a goal ends the attempt without costing the robot the rewards it would
    have gone on earning."""
    terms, time_out = [], []
    for name, p in (task_cfg.get("terminations") or {}).items():
        if p is None:  # `task.terminations.<term>=null` switches it off
            continue
        p = params(p, f"task.terminations.{name}")
        flag = p.pop("time_out", False)
        if not isinstance(flag, bool):
            raise ValueError(f"task.terminations.{name}.time_out must be true or false, got {flag!r}")
        terms.append(TERMINATIONS.bind(name, p, "task.terminations"))
        time_out.append(flag)
    return terms, time_out
