"""Every experiment config composes and builds an env, and differs from its parent by exactly
the change it states (the thesis's "experiment K = experiment J + a change"): every key that
differs is named in `experiment.changes`, itself or by its group (`robot` for a swapped profile)."""

import pytest
from omegaconf import OmegaConf

from bezlab.envs.factory import compose_config, env_from_config
from bezlab.training.sweep import experiment_override, experiments
from helpers import flat

EXPERIMENTS = experiments()  # <family>/<name>: conf/experiment/<family>/<name>.yaml


def composed(name):
    cfg = compose_config("train", [experiment_override(name)])
    return cfg, flat({k: v for k, v in OmegaConf.to_container(cfg, resolve=True).items() if k != "experiment"})


def test_the_thesis_families_are_all_there():
    assert {f"walk/walk_{i}" for i in range(1, 7)} <= set(EXPERIMENTS)
    assert {f"kick/kick_{i}" for i in range(1, 34)} <= set(EXPERIMENTS)


@pytest.mark.parametrize("name", EXPERIMENTS)
def test_experiment_composes_builds_an_env_and_states_its_change(name):
    cfg, values = composed(name)
    meta = cfg.experiment
    family = name.split("/")[0]
    assert name in (meta.name, f"{family}/{meta.name}") and meta.change
    env = env_from_config(OmegaConf.merge(cfg, {"num_envs": 2}))
    assert env.num_envs == 2
    if meta.parent is None:
        return
    parent_id = meta.parent if "/" in meta.parent else f"{family}/{meta.parent}"  # a parent in the same family
    assert parent_id in EXPERIMENTS, f"{name} names a parent {meta.parent!r} that does not exist"
    _, parent = composed(parent_id)
    missing = object()
    differing = {k for k in values.keys() | parent.keys() if values.get(k, missing) != parent.get(k, missing)}
    # a stated change is a key, or a whole group when a profile is swapped (robot, sim, algo)
    covers = lambda change, key: key == change or key.startswith(change + ".")  # noqa: E731
    unstated = sorted(k for k in differing if not any(covers(c, k) for c in meta.changes))
    unchanged = sorted(c for c in meta.changes if not any(covers(c, k) for k in differing))
    assert not unstated and not unchanged, (f"{name} vs {meta.parent}: changed but not stated {unstated}; "
                                            f"stated but not changed {unchanged}")
