"""Warm starts: a checkpoint's networks fitted to a run's actor and critic (`init_from`), and the
shape check every load goes through (`resume` too)."""

from __future__ import annotations

import logging

import torch
from omegaconf import DictConfig

from bezlab.nn.models import privileged_from_plain, privileged_prefix, set_policy_std, widen_observation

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
    after the ones it was trained with (the policy's, or the privileged critic's), with its
    networks widened to read them (each new input at zero weight: the policy and its values
    start as they were). Other changes to the observation are refused by `load_weights`, as before."""
    old_dim = int(start.get("obs_dim", obs_dim))
    old_cfg = (start.get("config") or {}).get("task") or {}
    added = _appended(old_cfg.get("observations"), cfg.task.observations) and old_dim != obs_dim
    privileged = _privileged_dims(start.get("critic"), critic)
    if privileged is not None and privileged[0] == 0 and not old_cfg.get("critic_observations"):
        # a plain critic given privileged inputs: the same values, the new inputs at zero weight
        start = dict(start, critic=privileged_from_plain(start["critic"], critic))
        log.info("init_from=%s: its critic now reads %s too, at zero weight", cfg.init_from,
                 list(cfg.task.critic_observations))
        privileged = (privileged[1], privileged[1])
    added_privileged = (privileged is not None and privileged[0] != privileged[1]
                        and _appended(old_cfg.get("critic_observations"), cfg.task.get("critic_observations")))
    if not added and not added_privileged:
        return start
    start = dict(start)
    if added:
        start["actor"] = widen_observation(start["actor"], actor, old_dim, obs_dim)
        log.info("init_from=%s: observation terms %s added after its own; their inputs start at zero weight",
                 cfg.init_from, list(cfg.task.observations)[len(old_cfg["observations"]):])
    if "critic" in start:
        new_dim = obs_dim if added else old_dim
        start["critic"] = widen_observation(start["critic"], critic, old_dim, new_dim, privileged)
        if added_privileged:
            log.info("init_from=%s: critic observation terms %s added after its own; their inputs start at zero weight",
                     cfg.init_from, list(cfg.task.critic_observations)[len(old_cfg["critic_observations"]):])
    return start


def _appended(old_terms, new_terms) -> bool:
    """Whether `new_terms` are `old_terms` with more after them."""
    old_terms, new_terms = list(old_terms or []), list(new_terms or [])
    return bool(old_terms) and len(new_terms) > len(old_terms) and new_terms[:len(old_terms)] == old_terms


def _privileged_dims(start_critic: dict | None, critic) -> tuple[int, int] | None:
    """(old, new) input sizes of a privileged critic's own inputs, read from its normaliser in the
    checkpoint (0 where it had none) and in this run's critic; None where this one has none."""
    prefix = privileged_prefix(critic)
    if prefix is None or not start_critic:
        return None
    old = start_critic.get(f"{prefix}mean")
    return (0 if old is None else old.shape[-1]), critic.extra_norms["critic_observation"].mean.shape[-1]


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


def check_optimizer_source(start: dict | None, init_from: str | None) -> None:
    """`algo.init_from_optim` needs `init_from` a run's checkpoint: a shipped policy keeps no optimiser state."""
    if start is None:
        raise ValueError("algo.init_from_optim=true needs init_from=<a run's checkpoint.pt> to take Adam's moments from")
    if "optim" not in start:
        raise ValueError(f"init_from={init_from}: algo.init_from_optim needs a run's checkpoint.pt; a shipped "
                         "policy keeps no optimiser state (set algo.init_from_optim=false)")


def warm_start_optimizer(optim: torch.optim.Optimizer, start: dict, source: str) -> None:
    """Start `optim` from the Adam state saved in run checkpoint `start` (`algo.init_from_optim`),
    at this run's own learning rates. Why: a fresh Adam's first steps are each about lr in every
    weight, whatever the gradient's size, so a warm-started policy jumps (KL ~0.2 in its first
    update, ~2.7 once its std is narrowed to 0.12) before the moments settle. The saved moments
    must belong to parameters of the same shapes: the same networks and losses as that run.
    Measured on the thesis walk: it kept a fine-tune narrowed to std 0.12, and did worse than a
    fresh Adam at the saved std (README), hence off by default."""
    params = [p for group in optim.param_groups for p in group["params"]]
    saved = start["optim"]
    saved_ids = [i for group in saved["param_groups"] for i in group["params"]]
    shapes_fit = len(saved_ids) == len(params) and all(
        saved["state"].get(i, {}).get("exp_avg", p).shape == p.shape for i, p in zip(saved_ids, params))
    if not shapes_fit:
        raise ValueError(f"{source}: its optimiser state does not fit this run's parameters (networks, "
                         "critic inputs or losses changed); set algo.init_from_optim=false")
    lrs = [group["lr"] for group in optim.param_groups]
    optim.load_state_dict(saved)
    for group, lr in zip(optim.param_groups, lrs):  # this run's learning rate, not where that one ended
        group["lr"] = lr
