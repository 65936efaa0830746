"""`make_env(task, num_envs, **overrides)`: the env from the Hydra configs in `conf/`."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from importlib import resources
from pathlib import Path

from hydra import compose, initialize_config_dir
from hydra.core.global_hydra import GlobalHydra
from omegaconf import DictConfig, OmegaConf

from bezlab.envs.bez_env import BezEnv


def config_dir() -> Path:
    """The directory holding bezlab's Hydra configs (`conf/`, installed as `bezlab.conf`)."""
    return Path(str(resources.files("bezlab.conf")))


def available(group: str) -> list[str]:
    """Names of the configs in a group, e.g. available("task") -> ["walk", ...]."""
    return sorted(p.stem for p in (config_dir() / group).glob("*.yaml"))


def compose_config(name: str, overrides: Sequence[str] = ()) -> DictConfig:
    """Compose `conf/<name>.yaml` with Hydra command-line style overrides."""
    if GlobalHydra.instance().is_initialized():  # inside a Hydra app: use its search path
        return compose(config_name=name, overrides=list(overrides))
    with initialize_config_dir(config_dir=str(config_dir()), version_base=None):
        return compose(config_name=name, overrides=list(overrides))


def env_config(task: str = "walk", /, num_envs: int = 64, overrides: Sequence[str] = (),
               **kwargs) -> DictConfig:
    """The env config: `conf/env.yaml` with `task`, Hydra `overrides` and nested keyword overrides
    (e.g. `sim={"substeps": 4}`); an unknown key is an error naming it."""
    if task not in available("task"):
        raise ValueError(f"unknown task {task!r}; available: {available('task')}")
    cfg = compose_config("env", [f"task={task}", *overrides])
    cfg.num_envs = num_envs
    if kwargs:
        OmegaConf.set_struct(cfg, True)
        for open_node in ("observations", "rewards", "terminations", "params"):
            if open_node in cfg.task:  # term names are checked against their registries instead
                OmegaConf.set_struct(cfg.task[open_node], False)
        try:
            cfg = OmegaConf.merge(cfg, OmegaConf.create(_plain(kwargs)))
        except Exception as err:  # omegaconf's ConfigKeyError names the key
            raise ValueError(f"bad override: {err}") from None
    return cfg


def _plain(value):
    if isinstance(value, Mapping):
        return {k: _plain(v) for k, v in value.items()}
    return value


def make_env(task: str = "walk", /, num_envs: int = 64, overrides: Sequence[str] = (),
             seed: int | None = None, **kwargs) -> BezEnv:
    """A batch-locked BezEnv of `num_envs` robots for `task`.

    >>> env = make_env("walk", 16, ["task.params.goal_mode=random"], sim={"substeps": 4})
    >>> env = make_env("walk", 16, task={"rewards": {"upright": {"weight": 0.5}}})

    `task` is positional, so a `task=` keyword overrides the task config instead.
    """
    cfg = env_config(task, num_envs, overrides, **kwargs)
    return env_from_config(cfg, seed=seed)


def env_from_config(cfg: Mapping, seed: int | None = None) -> BezEnv:
    """A BezEnv from a composed config holding task, sim, robot and num_envs."""
    return BezEnv(cfg, num_envs=cfg["num_envs"], seed=cfg.get("seed") if seed is None else seed)
