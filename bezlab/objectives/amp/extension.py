"""The discriminator side of AMP inside bezlab-train (algo=amp): style rewards for each
collected batch, a replay buffer of policy transitions, and discriminator updates that run
beside the PPO minibatches. The losses are the `loss_*` of `AMPDiscriminatorLoss`, summed.

`algo.amp.discriminator_from=<run or checkpoint>` starts from that run's discriminator (bezlab-train
loads the checkpoint and passes it as `AMPStyle(..., start=)`);
`algo.amp.train_discriminator=false` then holds it fixed, so that the style reward is one
stationary reward for PPO to raise (a check of the policy side, and a way to fine-tune a policy
against a trained judge)."""

from __future__ import annotations

from collections.abc import Mapping

import torch
from tensordict import TensorDict, TensorDictBase

from bezlab.motion.sampler import TransitionSampler
from bezlab.objectives.amp.loss import (
    AMPDiscriminatorLoss,
    combine_rewards,
    make_discriminator,
    make_policy_replay_buffer,
    transition_pairs,
)
from bezlab.objectives.ppo import check_finite


def discriminator_step(loss: AMPDiscriminatorLoss, optim: torch.optim.Optimizer, expert: torch.Tensor,
                       policy: torch.Tensor) -> TensorDictBase:
    """One optimiser step on the summed `loss_*` of reference against policy transitions."""
    out = loss(loss.make_batch(expert, policy))
    total = sum(v for k, v in out.items() if k.startswith("loss_"))
    optim.zero_grad()
    total.backward()
    optim.step()
    return out


class AMPStyle:
    """AMP as an extension of `bezlab.objectives.ppo.PPO`: `shape_reward(batch)` after collection
    (the style reward into ("next", "reward")), `update()` per PPO minibatch (a discriminator step)."""

    def __init__(self, cfg: Mapping, control_dt: float, seed: int = 0, robot: Mapping | None = None,
                 start: Mapping | None = None, device: torch.device | str = "cpu"):
        """`start`: the checkpoint dict of the run `cfg.discriminator_from` names, loaded by the
        caller (`bezlab.training.checkpoint.load`; this layer reads no run directories); its
        discriminator is where this one starts."""
        self.cfg = cfg
        # the clips must be ones Bez can perform in the physics profile it trains in (`robot`)
        self.sampler = TransitionSampler(list(cfg["clips"]), dt=control_dt, k=2, seed=seed, robot=robot)
        self.loss = AMPDiscriminatorLoss(
            make_discriminator(self.sampler.observation_dim, tuple(cfg["hidden"])),
            loss_type=cfg["loss_type"], gradient_penalty_coef=cfg["gradient_penalty_coef"],
            logit_reg_coef=cfg["logit_reg_coef"], weight_decay_coef=cfg["weight_decay_coef"],
            reward_scale=cfg["reward_scale"]).to(device)  # the env's: the style reward joins its batches there
        self.optim = torch.optim.Adam(self.loss.parameters(), lr=float(cfg["lr"]))
        self.buffer = make_policy_replay_buffer(int(cfg["buffer_size"]))
        self.batch_size = int(cfg["batch"])
        if cfg.get("discriminator_from"):
            source = f"algo.amp.discriminator_from={cfg['discriminator_from']}"
            if start is None:
                raise ValueError(f"{source}: pass that run's checkpoint as AMPStyle(..., start=checkpoint.load(...))")
            if "amp" not in start:
                raise ValueError(f"{source} is not an AMP run's checkpoint")
            self.loss.load_state_dict(start["amp"]["loss"])
        elif start is not None:
            raise ValueError("AMPStyle(start=...) is the checkpoint of algo.amp.discriminator_from, which is not set")
        self.trains = bool(cfg.get("train_discriminator", True))
        if not self.trains:
            self.loss.eval()  # fixed weights and fixed input statistics

    @torch.no_grad()
    def shape_reward(self, batch: TensorDictBase) -> dict[str, float]:
        """reward <- task_weight * task reward + style_weight * style reward; store the transitions."""
        reward = batch["next", "reward"]
        style = self.loss.style_reward(transition_pairs(batch, drop_unstable=False)).reshape(reward.shape)
        style = style * (~batch["next", "unstable"]).to(style.dtype)  # a blown-up step earns nothing
        batch["next", "reward"] = combine_rewards(reward, style, float(self.cfg["task_weight"]),
                                                  float(self.cfg["style_weight"]))
        pairs = transition_pairs(batch)
        self.buffer.extend(TensorDict({"policy": pairs}, batch_size=[pairs.shape[0]]))
        return {"amp/style_reward": float(style.mean()), "amp/task_reward": float(reward.mean())}

    def update(self) -> dict[str, float]:
        """One discriminator step on reference windows against replayed policy transitions."""
        if not self.trains:
            return {}
        policy = self.buffer.sample(self.batch_size)["policy"]
        out = discriminator_step(self.loss, self.optim, self.sampler.sample(self.batch_size), policy)
        check_finite("AMP discriminator loss", out["loss_discriminator"].detach())
        return {f"amp/{k}": float(out[k].detach()) for k in (*self.loss.DIAGNOSTIC_KEYS, "loss_discriminator")}

    def state_dict(self) -> dict:
        return {"loss": self.loss.state_dict(), "optim": self.optim.state_dict()}

    def load_state_dict(self, state: Mapping) -> None:
        self.loss.load_state_dict(state["loss"])
        self.optim.load_state_dict(state["optim"])
