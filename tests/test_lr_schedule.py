"""algo.lr_schedule: linear lowers the learning rate's ceiling from its start to lr_min over the
run's frames; constant leaves the adaptive rule alone."""

from __future__ import annotations

import csv

import pytest
import torch

from bezlab.envs.factory import compose_config
from bezlab.objectives.ppo import adapt_lr, lr_ceiling
from bezlab.schema import check_train
from bezlab.train import train

ADAPTIVE = {"kl_target": 0.008, "lr": 3e-4, "lr_min": 1e-5, "lr_max": 3e-4, "lr_schedule": "linear"}


def optimiser(lr: float) -> torch.optim.Optimizer:
    return torch.optim.Adam([torch.nn.Parameter(torch.zeros(1))], lr=lr)


def test_the_linear_ceiling_falls_from_lr_max_to_lr_min():
    assert lr_ceiling(ADAPTIVE, 0.0) == pytest.approx(3e-4)
    assert lr_ceiling(ADAPTIVE, 0.5) == pytest.approx(1.55e-4)
    assert lr_ceiling(ADAPTIVE, 1.0) == pytest.approx(1e-5)
    assert lr_ceiling(ADAPTIVE, 1.2) == pytest.approx(1e-5)  # past the last frame (a longer resume): held
    assert lr_ceiling({**ADAPTIVE, "lr_schedule": "constant"}, 0.5) is None
    fixed = {**ADAPTIVE, "kl_target": None, "lr": 1e-3, "lr_min": 0.0}  # no KL rule: lr itself falls
    assert lr_ceiling(fixed, 0.25) == pytest.approx(7.5e-4)


def test_the_adaptive_rate_stays_under_the_falling_ceiling():
    optim = optimiser(3e-4)
    # KL well under target: the rule would grow lr to 4.5e-4; the ceiling at half the run is 1.55e-4
    assert adapt_lr(optim, 0.0, ADAPTIVE, lr_ceiling(ADAPTIVE, 0.5)) == pytest.approx(1.55e-4)
    assert optim.param_groups[0]["lr"] == pytest.approx(1.55e-4)
    # KL over twice the target: lr / 1.5, already under the ceiling
    assert adapt_lr(optim, 0.1, ADAPTIVE, lr_ceiling(ADAPTIVE, 0.5)) == pytest.approx(1.55e-4 / 1.5)
    # constant: the rule alone, up to lr_max
    assert adapt_lr(optimiser(1e-4), 0.0, ADAPTIVE) == pytest.approx(1.5e-4)
    fixed = {**ADAPTIVE, "kl_target": None, "lr": 1e-3, "lr_min": 0.0}
    assert adapt_lr(optimiser(1e-3), 0.0, fixed, lr_ceiling(fixed, 0.25)) == pytest.approx(7.5e-4)


def test_a_training_run_ends_at_lr_min(tmp_path):
    cfg = compose_config("train", ["num_envs=4", "algo.horizon=8", "algo.minibatch=32", "algo.hidden=[8,8]",
                                   "frames=128", "algo.kl_target=null", "algo.lr=1e-3", "algo.lr_min=0",
                                   "algo.lr_schedule=linear", "eval.episodes=0", "record.steps=0"])
    train(cfg, tmp_path)
    rows = [(int(f), float(v)) for f, v in csv.reader(open(tmp_path / "train" / "scalars" / "lr.csv"))]
    assert [f for f, _ in rows] == [32, 64, 96, 128]
    assert [v for _, v in rows] == pytest.approx([7.5e-4, 5e-4, 2.5e-4, 0.0])  # 1 - frames / 128


def test_lr_schedule_names_its_allowed_values():
    with pytest.raises(ValueError, match=r"algo.lr_schedule must be one of \['constant', 'linear'\]"):
        check_train(compose_config("train", ["algo.lr_schedule=cosine"]))
    with pytest.raises(ValueError, match=r"algo.lr_schedule must be one of \['constant', 'linear'\]"):
        lr_ceiling({**ADAPTIVE, "lr_schedule": "cosine"}, 0.0)  # PPO built from an unchecked config
