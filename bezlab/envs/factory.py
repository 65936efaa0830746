"""`make_env(task, num_envs, **overrides)`: the env from the Hydra configs in `conf/`."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from importlib import resources
from pathlib import Path

from hydra import compose, initialize_config_dir
from hydra.core.global_hydra import GlobalHydra
from omegaconf import DictConfig, OmegaConf, open_dict

from bezlab.envs.bez_env import BezEnv
from bezlab.schema import check_env


def config_dir() -> Path:
    """The directory holding bezlab's Hydra configs (`conf/`, installed as `bezlab.conf`)."""
    return Path(str(resources.files("bezlab.conf")))


def available(group: str) -> list[str]:
    """Names of the configs in a group, e.g. available("task") -> ["walk", ...]."""
    return sorted(p.stem for p in (config_dir() / group).glob("*.yaml") if not p.stem.startswith("_"))  # _base: shared parts


def compose_config(name: str, overrides: Sequence[str] = ()) -> DictConfig:
    """Compose `conf/<name>.yaml` with Hydra command-line style overrides."""
    if GlobalHydra.instance().is_initialized():  # inside a Hydra app: use its search path
        return compose(config_name=name, overrides=list(overrides))
    with initialize_config_dir(config_dir=str(config_dir()), version_base=None):
        return compose(config_name=name, overrides=list(overrides))


def env_config(task: str | None = None, /, num_envs: int = 64, overrides: Sequence[str] = (),
               **kwargs) -> DictConfig:
    """The env config: `conf/env.yaml` with `task` (default "walk"), Hydra `overrides` and nested
    keyword overrides (e.g. `sim={"substeps": 4}`); an unknown key is an error naming it.

    A string `task=` keyword names the task, like the positional argument; a mapping `task=`
    overrides the task config."""
    if isinstance(kwargs.get("task"), str):
        if task is not None:
            raise ValueError(f"task given twice: {task!r} and task={kwargs['task']!r}")
        task = kwargs.pop("task")
    task = "walk" if task is None else task
    if task not in available("task"):
        raise ValueError(f"unknown task {task!r}; available: {available('task')}")
    cfg = compose_config("env", [f"task={task}", *overrides])
    cfg.num_envs = num_envs
    for key, value in kwargs.items():  # a group takes a mapping; merging a scalar in would replace it
        if OmegaConf.is_dict(cfg.get(key)) and not isinstance(value, Mapping):
            raise ValueError(f"bad override {key}={value!r}: {key} is a config group and takes a mapping, "
                             f"e.g. {key}={{<key>: <value>}}")
    if kwargs:
        OmegaConf.set_struct(cfg, True)
        for open_node in ("observations", "critic_observations", "rewards", "terminations", "params"):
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


def make_env(task: str | None = None, /, num_envs: int = 64, overrides: Sequence[str] = (),
             seed: int | None = None, device: str | None = None, amp: bool = False, **kwargs) -> BezEnv:
    """A batch-locked BezEnv of `num_envs` robots for `task` (default "walk"), on its physics' device.

    >>> env = make_env("walk", 16, ["task.params.goal_mode=random"], sim={"substeps": 4})
    >>> env = make_env(task="kick", num_envs=16)
    >>> env = make_env("walk", 16, task={"rewards": {"upright": {"weight": 0.5}}})

    A string `task=` keyword is the task's name; a mapping `task=` overrides the task config.
    `seed=None` uses the config's `seed` (0 by default). `device` None is the physics' (the CPU for
    MuJoCo's C engine; with `sim.backend=warp`, cuda when warp sees a GPU); any other must name it.
    `amp=True` adds ("amp_obs"), what an AMP discriminator reads (bezlab.objectives.amp.AMPStyle).
    """
    cfg = env_config(task, num_envs, overrides, **kwargs)
    if amp:  # the discriminator's view of each state, ("amp_obs"), beside the policy's observation
        with open_dict(cfg):
            cfg.task.amp_observation = True
    return env_from_config(cfg, seed=seed, device=device)


def env_from_config(cfg: Mapping, seed: int | None = None, device: str | None = None) -> BezEnv:
    """A BezEnv from a composed config holding task, sim, robot and num_envs, checked against
    bezlab.schema first (an unknown key or a bad value names its field)."""
    check_env(cfg)
    return BezEnv(cfg, num_envs=cfg["num_envs"], seed=cfg.get("seed") if seed is None else seed, device=device)
