"""Warm starts: a checkpoint's networks fitted to a run's actor and critic (`init_from`), and the
shape check every load goes through (`resume` too)."""

from __future__ import annotations

import logging

import torch
from omegaconf import DictConfig

from bezlab.nn.models import set_policy_std, widen_observation

log = logging.getLogger("bezlab.train")


def load_weights(module: torch.nn.Module, state: dict, source: str) -> None:
    """load_state_dict with an error that says what to keep when the shapes differ."""
    try:
        module.load_state_dict(state)
    except RuntimeError as err:
        raise ValueError(f"{source}: its networks do not fit this config ({str(err).splitlines()[0]}...); "
                         "keep algo.hidden, algo.lstm_hidden and task.observations as they were") from None


def widened_start(start: dict, cfg: DictConfig, obs_dim: int, actor, critic) -> dict:
    """The init_from checkpoint `start` as it is, or, where this config adds observation terms
    after the ones it was trained with, with its networks widened to read them (each new input
    at zero weight: the policy starts as it was). Other changes to the observation are refused
    by `load_weights`, as before."""
    old_dim = int(start.get("obs_dim", obs_dim))
    old_terms = list(((start.get("config") or {}).get("task") or {}).get("observations") or [])
    new_terms = list(cfg.task.observations)
    if old_dim == obs_dim or not old_terms or new_terms[:len(old_terms)] != old_terms:
        return start
    start = dict(start)
    start["actor"] = widen_observation(start["actor"], actor, old_dim, obs_dim)
    if "critic" in start:
        start["critic"] = widen_observation(start["critic"], critic, old_dim, obs_dim)
    log.info("init_from=%s: observation terms %s added after its own; their inputs start at zero weight",
             cfg.init_from, new_terms[len(old_terms):])
    return start


def fits(module: torch.nn.Module, state: dict) -> bool:
    """Whether `state` has exactly `module`'s tensors, each of its shape (load_state_dict would take it)."""
    own = module.state_dict()
    return own.keys() == state.keys() and all(own[k].shape == state[k].shape for k in own)


def warm_start(actor, critic, start: dict, cfg: DictConfig, obs_dim: int, source: str) -> None:
    """Load checkpoint `start` (an earlier stage's policy and normalisation) into `actor` and,
    where it fits, `critic`: widened for observation terms added after its own, its critic left
    fresh where the critic's input changed, its std reset where `algo.init_from_std` says."""
    start = widened_start(start, cfg, obs_dim, actor, critic)
    load_weights(actor, start["actor"], source)
    if "critic" in start and fits(critic, start["critic"]):
        load_weights(critic, start["critic"], source)
    elif "critic" in start:  # e.g. a privileged critic group added: the critic's input changed
        log.warning("%s: its critic does not fit this config (task.critic_observations changed?): "
                    "the critic starts fresh", source)
    else:  # policies shipped before 2026-12-21 kept their actor only
        log.info("%s has no critic: the critic starts fresh (algo.critic_warmup trains it alone first)", source)
    if cfg.algo.get("init_from_std") is not None:  # explore less around the policy it starts from
        set_policy_std(actor, cfg.algo.init_from_std)
