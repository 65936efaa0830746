"""AMP composed with PPO in bezlab-train (algo=amp): the env serves AMP observations, the
discriminator trains beside PPO on the same batches, its diagnostics are logged and its state is
checkpointed. (Whether a short run raises the style reward is not asserted: in 40k frames the
discriminator wins, as AMP's does early on; see the issue notes.)"""

import math

import torch

from bezlab.envs.factory import compose_config
from bezlab.train import train
from bezlab.training import checkpoint

TINY = ["task=jump", "algo=amp", "num_envs=16", "algo.horizon=16", "algo.minibatch=256",
        "algo.hidden=[64,64]", "algo.amp.hidden=[64,64]", "eval.episodes=0", "record.steps=0",
        "task.episode_length_s=1.0"]


def test_amp_run_trains_the_discriminator_beside_ppo(tmp_path):
    metrics = train(compose_config("train", TINY + ["frames=16384"]), tmp_path)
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
    from bezlab.training.amp import AMPStyle
    from omegaconf import open_dict

    cfg = compose_config("train", TINY)
    with open_dict(cfg):
        cfg.task.amp_observation = True
    env = env_from_config(cfg)
    amp = AMPStyle(cfg.algo.amp, env.sim.control_dt, seed=0)
    batch = env.rollout(8, break_when_any_done=False)
    assert torch.equal(batch["next", "reward"], torch.zeros_like(batch["next", "reward"]))
    stats = amp.add_style_reward(batch)
    reward = batch["next", "reward"]
    assert (reward >= 0).all() and (reward <= 1).all() and reward.sum() > 0
    assert stats["amp/style_reward"] == float(reward.mean())
    assert len(amp.buffer) == 16 * 8 - int(batch["next", "unstable"].sum())
