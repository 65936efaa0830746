"""AMP composed with PPO in bezlab-train (algo=amp): the env serves AMP observations, the
discriminator trains beside PPO on the same batches, its diagnostics are logged and its state is
checkpointed; and PPO raises the style reward of a discriminator held fixed.

With the discriminator training alongside, a run this short does not raise the logged style
reward: the discriminator learns faster than the policy (accuracy ~1 within a few iterations),
as in AMP's early phase. Held fixed, the reward is stationary and the policy must climb it."""

import math

import numpy as np
import pytest
import torch

from bezlab.envs.factory import compose_config
from bezlab.train import train
from bezlab.training import checkpoint

pytestmark = pytest.mark.slow  # trains policies: deselect with -m 'not slow'

TINY = ["task=jump", "algo=amp", "num_envs=16", "algo.horizon=16", "algo.minibatch=256",
        "algo.hidden=[64,64]", "algo.amp.hidden=[64,64]", "eval.episodes=0", "record.steps=0",
        "task.episode_length_s=1.0"]


@pytest.fixture(scope="module")
def amp_run(tmp_path_factory):
    run = tmp_path_factory.mktemp("amp_run")
    return run, train(compose_config("train", TINY + ["frames=16384"]), run)


def test_amp_run_trains_the_discriminator_beside_ppo(amp_run):
    tmp_path, metrics = amp_run
    for key in ("amp/accuracy", "amp/score_expert", "amp/score_policy", "amp/gradient_penalty",
                "amp/style_reward", "amp/loss_discriminator"):
        assert key in metrics and math.isfinite(metrics[key]), key
    # the discriminator tells the reference jump from the policy: +1 data, -1 policy targets
    assert metrics["amp/accuracy"] > 0.9
    assert metrics["amp/score_expert"] > 0.0 > metrics["amp/score_policy"]
    assert 0.0 <= metrics["amp/style_reward"] <= 1.0  # max(0, 1 - 0.25 (d - 1)^2)
    ckpt = checkpoint.load(tmp_path)
    assert {"loss", "optim"} <= set(ckpt["amp"]) and any("discriminator" in k for k in ckpt["amp"]["loss"])


def test_amp_style_reward_replaces_the_task_reward_for_the_jump(tmp_path):
    """task_weight 0: the PPO return is the style reward alone, and it is positive."""
    from bezlab.envs.factory import env_from_config
    from bezlab.objectives.amp import AMPStyle
    from omegaconf import open_dict

    cfg = compose_config("train", TINY)
    with open_dict(cfg):
        cfg.task.amp_observation = True
    env = env_from_config(cfg)
    amp = AMPStyle(cfg.algo.amp, env.sim.control_dt, seed=0)
    batch = env.rollout(8, break_when_any_done=False)
    assert torch.equal(batch["next", "reward"], torch.zeros_like(batch["next", "reward"]))
    stats = amp.shape_reward(batch)
    reward = batch["next", "reward"]
    assert (reward >= 0).all() and (reward <= 1).all() and reward.sum() > 0
    assert stats["amp/style_reward"] == float(reward.mean())
    assert len(amp.buffer) == 16 * 8 - int(batch["next", "unstable"].sum())


def style_curve(run) -> np.ndarray:
    return np.loadtxt(run / "train" / "scalars" / "amp" / "style_reward.csv", delimiter=",", ndmin=2)[:, 1]


def test_ppo_raises_the_style_reward_of_a_fixed_discriminator(amp_run, tmp_path):
    """A fresh policy against the first run's discriminator, held fixed: its style reward, the
    only reward of the jump, rises (logged per batch; the first tenth against the last quarter)."""
    judge_run, _ = amp_run
    train(compose_config("train", TINY + ["frames=49152", "num_envs=32", "algo.horizon=32",
                                          f"algo.amp.discriminator_from={judge_run}",
                                          "algo.amp.train_discriminator=false"]), tmp_path)
    curve = style_curve(tmp_path)
    first, last = curve[: len(curve) // 10].mean(), curve[-len(curve) // 4:].mean()
    # seeds 0-2 measured +0.13 to +0.18; with algo.lr=0 (the policy never changes) -0.01
    assert last > first + 0.08, (first, last)


def test_eval_style_judges_the_run_against_an_untrained_policy(amp_run, capsys):
    from bezlab.cli import eval_main

    run, _ = amp_run
    eval_main([f"checkpoint={run}", "episodes=2", "style=true"])
    out = capsys.readouterr().out
    assert "style under a fresh judge" in out and "style_trained" in out


def test_eval_style_of_a_run_without_amp_needs_clips(tmp_path):
    from bezlab.evaluation.style import reference_clips
    from bezlab.training import checkpoint

    checkpoint.save_atomic({"config": {"algo": {"name": "ppo"}}}, tmp_path / "checkpoint.pt")
    with pytest.raises(ValueError, match=r"style=true clips=\[walk\]"):
        reference_clips(str(tmp_path))
    assert reference_clips(str(tmp_path), ["walk"]) == ["walk"]
