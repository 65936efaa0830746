"""AMP inside TorchRL's own PPOTrainer through bezlab's documented hook: the style reward is
mixed into the collected batch before GAE and the discriminator learns after each PPO step."""

from __future__ import annotations

import pytest
import torch
from torchrl.trainers.algorithms import PPOTrainer

import bezlab
from bezlab.envs.factory import compose_config
from bezlab.nn.models import make_actor_critic
from bezlab.objectives.amp import AMPStyle
from bezlab.objectives.trainer_hook import ExtensionHook

pytestmark = pytest.mark.slow  # trains for a few seconds


def test_amp_style_runs_inside_torchrls_ppo_trainer(seed):
    algo = compose_config("train", ["algo=amp", "algo.amp.clips=[walk]", "algo.amp.task_weight=0.5",
                                    "algo.amp.style_weight=0.5", "algo.hidden=[32,32]"]).algo
    env = bezlab.make_env("walk", 8, amp=True, seed=seed)
    actor, critic, _ = make_actor_critic(env.obs_dim, env.action_spec, algo)
    amp = AMPStyle(algo.amp, env.control_dt, seed=seed)
    before = [p.detach().clone() for p in amp.loss.parameters()]
    trainer = PPOTrainer.from_env(env, actor=actor, critic=critic, total_frames=3 * 128, frames_per_batch=128,
                                  minibatch_size=64, num_epochs=1, progress_bar=False, save_trainer_file=None)
    raw, shaped = [], []  # ("next", "reward") before and after the hook, in the order ops run
    trainer.register_op("batch_process", lambda b: raw.append(b["next", "reward"].clone()) or b)
    hook = ExtensionHook(amp)
    hook.register(trainer, name="amp")
    trainer.register_op("batch_process", lambda b: shaped.append(b["next", "reward"].clone()) or b)
    trainer.train()
    assert len(shaped) == 3 and all(torch.isfinite(r).all() for r in shaped)
    for task, mixed in zip(raw, shaped):  # GAE (pre_epoch) reads the mix, not the task reward
        assert not torch.allclose(task, mixed)
    assert {"amp/style_reward", "amp/task_reward"} <= set(hook.metrics)
    assert any(not torch.equal(a, b) for a, b in zip(before, amp.loss.parameters()))
    assert set(hook.state_dict()) == {"loss", "optim"}  # saved with the trainer (register_module)
