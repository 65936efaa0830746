"""A PPO extension (AMP's style reward, or any object with `shape_reward(batch)`, `update()`,
`state_dict()` / `load_state_dict()`) hooked into TorchRL's own trainers:

    trainer = PPOTrainer.from_env(env, actor=actor, critic=critic, total_frames=...)
    ExtensionHook(AMPStyle(algo.amp, env.control_dt)).register(trainer, name="amp")
    trainer.train()

`shape_reward` runs as a "batch_process" op, on each collected batch before the trainer's GAE
(a "pre_epoch" op) reads ("next", "reward"); `update` runs as a "post_optim" op, after every
optimiser step of the policy (AMP's discriminator step); the extension's state is saved with the
trainer's checkpoints (`register_module`), and its metrics are logged under their own names
("pre_steps_log").
"""

from __future__ import annotations

from tensordict import TensorDictBase
from torchrl.trainers import TrainerHookBase


class ExtensionHook(TrainerHookBase):
    """Runs a PPO extension inside a TorchRL `Trainer` (e.g. `PPOTrainer`)."""

    def __init__(self, extension):
        if hasattr(extension, "policy_loss"):  # TorchRL's trainer sums its own loss module's outputs only
            raise ValueError(f"{type(extension).__name__} adds a loss term; run it in bezlab.objectives.ppo.PPO, "
                             "whose update sums extension losses, not in a TorchRL Trainer")
        self.extension = extension
        self.metrics: dict[str, float] = {}

    def shape(self, batch: TensorDictBase) -> TensorDictBase:
        self.metrics = dict(self.extension.shape_reward(batch))
        return batch

    def update(self) -> None:
        self.metrics |= self.extension.update()

    def log(self, batch: TensorDictBase | None) -> dict[str, float]:
        return dict(self.metrics)

    def state_dict(self) -> dict:
        return self.extension.state_dict()

    def load_state_dict(self, state_dict: dict) -> None:
        self.extension.load_state_dict(state_dict)

    def register(self, trainer, name: str = "ppo_extension") -> None:
        trainer.register_op("batch_process", self.shape)
        trainer.register_op("post_optim", self.update)
        trainer.register_op("pre_steps_log", self.log)
        trainer.register_module(name, self)
