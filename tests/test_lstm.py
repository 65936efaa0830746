"""The LSTM policy option trains through the collector's recurrent-state handling."""

import pytest
import torch

from bezlab.envs.factory import compose_config, env_from_config
from bezlab.nn.models import lstm_of, make_actor_critic
from bezlab.train import train
from bezlab.training import checkpoint

pytestmark = pytest.mark.slow  # trains policies: deselect with -m 'not slow'

TINY = ["num_envs=8", "frames=768", "algo.horizon=16", "algo.minibatch=64", "algo.hidden=[16,16]",
        "algo.lstm_hidden=16", "task.episode_length_s=0.5", "eval.episodes=0", "record.steps=0"]


def test_lstm_policy_trains_for_a_few_iterations(tmp_path):
    cfg = compose_config("train", TINY)
    metrics = train(cfg, tmp_path)
    assert metrics["frames"] == 768 and torch.isfinite(torch.tensor(metrics["loss/objective"]))
    ckpt = checkpoint.load(tmp_path)
    lstm_keys = [k for k in ckpt["actor"] if "lstm" in k]
    assert lstm_keys, "the saved policy has no LSTM weights"
    # the same seed builds the same initial LSTM: training moved its weights
    torch.manual_seed(cfg.seed)
    env = env_from_config(cfg)
    fresh, _, _ = make_actor_critic(env.obs_dim, env.action_spec, cfg.algo)
    assert lstm_of(fresh) is not None
    start = fresh.state_dict()
    assert any(not torch.equal(start[k], ckpt["actor"][k]) for k in lstm_keys)
