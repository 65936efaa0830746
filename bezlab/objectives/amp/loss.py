"""Adversarial Motion Priors (Peng et al. 2021): the discriminator loss and the style reward.

A discriminator D(s, s') scores AMP transitions (`bezlab.motion.features`: k consecutive AMP
observations, concatenated): reference-motion windows from `bezlab.motion.TransitionSampler`
against the policy's, which a replay buffer of recent policy transitions supplies.

    loss_discriminator    = E_data[(D - 1)^2] + E_policy[(D + 1)^2]          (least squares)
                          | BCE(D, 1) on data + BCE(D, 0) on policy          (loss_type="bce")
    loss_gradient_penalty = gradient_penalty_coef * E_data[ ||dD/dx||^2 ]    (x: normalised input)
    loss_logit_reg        = logit_reg_coef * ||W_last||^2                    (last layer's weights)
    loss_weight_decay     = weight_decay_coef * sum ||W||^2                  (all Linear weights)
    style reward          = reward_scale * max(0, 1 - 0.25 (D - 1)^2)        (least squares)
                          | reward_scale * -log(max(1 - sigmoid(D), 1e-4))   (BCE)

The paper writes the penalty as (w_gp / 2) E||grad||^2 with w_gp = 10: the default coefficient 5
is that w_gp / 2. Inputs are normalised by a running mean/std (`RunningNorm`, clipped at +-5)
whose statistics are buffers of this module (saved in its state_dict); by default `forward`
updates them from every batch it sees in training mode (expert and policy samples together).

Usage in a PPO loop: `bezlab.objectives.amp.AMPStyle` is this loss with its replay buffer and
reference sampler, as an extension of `bezlab.objectives.ppo.PPO` (experiments/examples/
ppo_amp_walk.py is the whole script):

    env = bezlab.make_env("walk", 32, amp=True)                 # adds ("amp_obs")
    amp = AMPStyle(cfg.algo.amp, env.control_dt)                # sampler at the env's rate
    ppo = PPO(actor, critic, norm, cfg.algo, extensions=[amp])  # style reward before GAE
    for batch in collector:
        ppo.update(batch)

By hand (TorchRL conventions: every `loss_*` entry is summed by the caller, other entries are
diagnostics); `transition_pairs` flattens a batch [N, T] to rows, so the style reward of a
batch is computed on its [N, T] pairs before any row is dropped:

    pairs = torch.cat([batch["amp_obs"], batch["next", "amp_obs"]], -1)       # [N, T, 2D]
    style = amp_loss.style_reward(pairs)                                     # [N, T, 1]
    batch["next", "reward"] = combine_rewards(batch["next", "reward"], style, w_task, w_style)
    buffer.extend(TensorDict({"policy": transition_pairs(batch)}, [n]))      # unstable rows dropped
    td = amp_loss.make_batch(sampler.sample(n), buffer.sample(n)["policy"])
    out = amp_loss(td)
    sum(v for k, v in out.items() if k.startswith("loss_")).backward()
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
import torch.nn.functional as F
from tensordict import TensorDict, TensorDictBase
from tensordict.utils import NestedKey
from torch import nn
from torchrl.data import LazyTensorStorage, ReplayBuffer
from torchrl.data.replay_buffers.samplers import RandomSampler
from torchrl.objectives import LossModule

from bezlab.nn.normalization import RunningNorm

ACTIVATIONS = {"relu": nn.ReLU, "elu": nn.ELU, "tanh": nn.Tanh, "silu": nn.SiLU, "leaky_relu": nn.LeakyReLU}


class AMPDiscriminator(nn.Module):
    """MLP from AMP transitions [..., in_dim] to one logit [..., 1]; `head` is the last layer."""

    def __init__(self, in_dim: int, hidden: tuple[int, ...] | list[int] = (1024, 512), activation: str = "relu",
                 head_init_scale: float = 1.0):
        super().__init__()
        if activation not in ACTIVATIONS:
            raise ValueError(f"activation must be one of {sorted(ACTIVATIONS)}, got {activation!r}")
        layers: list[nn.Module] = []
        last = int(in_dim)
        for h in hidden:
            layers += [nn.Linear(last, int(h)), ACTIVATIONS[activation]()]
            last = int(h)
        self.in_dim = int(in_dim)
        self.trunk = nn.Sequential(*layers)
        self.head = nn.Linear(last, 1)
        if head_init_scale != 1.0:
            with torch.no_grad():
                self.head.weight.mul_(head_init_scale)
                self.head.bias.zero_()

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.head(self.trunk(x))


def make_discriminator(in_dim: int, hidden=(1024, 512), activation: str = "relu",
                       head_init_scale: float = 1.0) -> AMPDiscriminator:
    """The AMP discriminator MLP (Peng et al. 2021 use 1024-512 ReLU units)."""
    return AMPDiscriminator(in_dim, tuple(hidden), activation, head_init_scale)


def make_policy_replay_buffer(capacity: int, batch_size: int | None = None,
                              device: str | torch.device | None = None) -> ReplayBuffer:
    """Replay buffer of policy AMP transitions: TorchRL ReplayBuffer, LazyTensorStorage (a ring
    of `capacity` rows: the oldest go first), uniform sampling. Extend it with TensorDicts of
    batch shape [n] holding the transitions (e.g. key "policy"), sample with `.sample(n)`."""
    storage = LazyTensorStorage(int(capacity), **({} if device is None else {"device": device}))
    return ReplayBuffer(storage=storage, sampler=RandomSampler(), batch_size=batch_size)


def transition_pairs(rollout: TensorDictBase, key: NestedKey = "amp_obs", drop_unstable: bool = True) -> torch.Tensor:
    """Policy AMP transitions [n, 2 * D] from a collected rollout: (obs_t, obs_t+1) taken from
    `rollout[key]` and `rollout["next", key]` (a step that ended an episode pairs with its terminal
    state, never with the next episode's first one). Rows whose ("next", "unstable") flag is set
    (the env reset a robot whose physics blew up inside that step) are dropped unless
    `drop_unstable=False`. Windows longer than 2 need a history of AMP observations in the env."""
    key = key if isinstance(key, tuple) else (key,)
    now, nxt = rollout.get(key), rollout.get(("next", *key))
    pairs = torch.cat([now, nxt], dim=-1).reshape(-1, 2 * now.shape[-1])
    if drop_unstable and ("next", "unstable") in rollout.keys(True):
        pairs = pairs[~rollout.get(("next", "unstable")).reshape(-1)]
    return pairs


class AMPDiscriminatorLoss(LossModule):
    """TorchRL loss of the AMP discriminator; see the module docstring for the formulas.

    Args:
        discriminator: module from normalised transitions [..., D] to logits [..., 1]
            (`make_discriminator`); its last nn.Linear is the one logit regularisation applies to
            (`.head` if it has one).
    Keyword Args:
        obs_dim: input size D (default: the discriminator's `in_dim` or first Linear's inputs).
        loss_type: "lsq" (least squares, +1 data / -1 policy, the AMP paper) or "bce".
        gradient_penalty_coef, logit_reg_coef, weight_decay_coef: weights of those loss terms.
        reward_scale: multiplies the style reward.
        normalize: normalise inputs with running statistics (saved in state_dict).
        update_normalizer: update those statistics in `forward` while in training mode.
        bce_reward_floor: the 1e-4 in -log(max(1 - sigmoid(D), floor)).
    """

    @dataclass
    class _AcceptedKeys:
        """Tensordict keys this loss reads and writes (change them with `set_keys`).

        Attributes:
            expert_observation: reference-motion transitions [..., D]. Default ("amp", "expert").
            policy_observation: policy transitions [..., D]. Default ("amp", "policy").
            style_reward: where `add_style_reward` writes the reward. Default ("amp", "style_reward").
        """

        expert_observation: NestedKey = ("amp", "expert")
        policy_observation: NestedKey = ("amp", "policy")
        style_reward: NestedKey = ("amp", "style_reward")

    tensor_keys: _AcceptedKeys
    default_keys = _AcceptedKeys

    LOSS_KEYS = ("loss_discriminator", "loss_gradient_penalty", "loss_logit_reg", "loss_weight_decay")
    DIAGNOSTIC_KEYS = ("score_expert", "score_policy", "accuracy", "accuracy_expert", "accuracy_policy",
                       "gradient_penalty")

    def __init__(self, discriminator: nn.Module, *, obs_dim: int | None = None, loss_type: str = "lsq",
                 gradient_penalty_coef: float = 5.0, logit_reg_coef: float = 0.05,
                 weight_decay_coef: float = 1e-4, reward_scale: float = 1.0, normalize: bool = True,
                 update_normalizer: bool = True, norm_clip: float = 5.0, bce_reward_floor: float = 1e-4):
        super().__init__()
        if loss_type not in ("lsq", "bce"):
            raise ValueError(f"loss_type must be 'lsq' or 'bce', got {loss_type!r}")
        self.discriminator = discriminator
        linears = [m for m in discriminator.modules() if isinstance(m, nn.Linear)]
        if not linears:
            raise ValueError("the discriminator has no nn.Linear layer")
        # the logit layer, by name (an attribute holding the module would register it twice)
        names = [n for n, m in discriminator.named_modules() if isinstance(m, nn.Linear)]
        self._head_name = "head" if isinstance(getattr(discriminator, "head", None), nn.Linear) else names[-1]
        if obs_dim is None:
            obs_dim = getattr(discriminator, "in_dim", None) or linears[0].in_features
        self.obs_dim = int(obs_dim)
        self.loss_type = loss_type
        self.gradient_penalty_coef = float(gradient_penalty_coef)
        self.logit_reg_coef = float(logit_reg_coef)
        self.weight_decay_coef = float(weight_decay_coef)
        self.reward_scale = float(reward_scale)
        self.update_normalizer = bool(update_normalizer)
        self.bce_reward_floor = float(bce_reward_floor)
        self.normalizer = RunningNorm(self.obs_dim, clip=norm_clip) if normalize else nn.Identity()
        self._in_keys = None

    # ------------------------------------------------------------------ TorchRL plumbing
    def _forward_value_estimator_keys(self, **kwargs) -> None:
        pass  # no value estimator

    def set_keys(self, **kwargs) -> None:
        super().set_keys(**kwargs)
        self._in_keys = None

    @property
    def in_keys(self):
        return [self.tensor_keys.expert_observation, self.tensor_keys.policy_observation]

    @in_keys.setter
    def in_keys(self, value):
        self._in_keys = value

    @property
    def out_keys(self):
        return list(self.LOSS_KEYS + self.DIAGNOSTIC_KEYS)

    @out_keys.setter
    def out_keys(self, value):
        pass

    # ------------------------------------------------------------------ pieces
    def normalize(self, x: torch.Tensor) -> torch.Tensor:
        return self.normalizer(x)

    @torch.no_grad()
    def update_statistics(self, *batches: torch.Tensor) -> None:
        """Merge batches [..., D] into the normaliser's running statistics."""
        if isinstance(self.normalizer, RunningNorm):
            for b in batches:
                self.normalizer.update(b.reshape(-1, self.obs_dim))

    def logits(self, x: torch.Tensor) -> torch.Tensor:
        """Discriminator logits [..., 1] of raw (unnormalised) transitions x [..., D]."""
        return self.discriminator(self.normalize(x))

    def _check(self, x: torch.Tensor, what: str) -> torch.Tensor:
        if x.shape[-1] != self.obs_dim:
            raise ValueError(f"{what} transitions have {x.shape[-1]} features, the discriminator takes {self.obs_dim}")
        return x.reshape(-1, self.obs_dim)

    def make_batch(self, expert: torch.Tensor, policy: torch.Tensor) -> TensorDict:
        """A TensorDict (batch size []) holding both under the configured keys."""
        td = TensorDict({}, batch_size=[])
        td.set(self.tensor_keys.expert_observation, expert)
        td.set(self.tensor_keys.policy_observation, policy)
        return td

    # ------------------------------------------------------------------ loss
    def forward(self, tensordict: TensorDictBase) -> TensorDict:
        expert = self._check(tensordict.get(self.tensor_keys.expert_observation), "expert")
        policy = self._check(tensordict.get(self.tensor_keys.policy_observation), "policy")
        param = next(self.discriminator.parameters())
        expert, policy = expert.to(param), policy.to(param)
        if self.update_normalizer and self.training:
            self.update_statistics(expert, policy)
        x_p = self.normalize(policy).detach()
        differentiable = torch.is_grad_enabled()
        with torch.enable_grad():  # the gradient penalty needs dD/dx, also for a no_grad evaluation
            x_e = self.normalize(expert).detach().requires_grad_(True)
            d_e = self.discriminator(x_e)
            grad, = torch.autograd.grad(d_e.sum(), x_e, create_graph=differentiable)
        if not differentiable:
            d_e = d_e.detach()
        gp = grad.pow(2).sum(-1).mean()
        d_p = self.discriminator(x_p)
        if self.loss_type == "lsq":
            loss_d = ((d_e - 1) ** 2).mean() + ((d_p + 1) ** 2).mean()
        else:
            loss_d = (F.binary_cross_entropy_with_logits(d_e, torch.ones_like(d_e))
                      + F.binary_cross_entropy_with_logits(d_p, torch.zeros_like(d_p)))
        zero = loss_d.new_zeros(())
        logit_reg = self.discriminator.get_submodule(self._head_name).weight.pow(2).sum() * self.logit_reg_coef if self.logit_reg_coef else zero
        wd = zero
        if self.weight_decay_coef:
            wd = sum(m.weight.pow(2).sum() for m in self.discriminator.modules()
                     if isinstance(m, nn.Linear)) * self.weight_decay_coef
        acc_e = (d_e.detach() > 0).float().mean()
        acc_p = (d_p.detach() < 0).float().mean()
        return TensorDict({
            "loss_discriminator": loss_d,
            "loss_gradient_penalty": self.gradient_penalty_coef * gp,
            "loss_logit_reg": logit_reg,
            "loss_weight_decay": wd,
            "score_expert": d_e.detach().mean(),
            "score_policy": d_p.detach().mean(),
            "accuracy": (acc_e + acc_p) / 2,
            "accuracy_expert": acc_e,
            "accuracy_policy": acc_p,
            "gradient_penalty": gp.detach(),
        }, batch_size=[])

    # ------------------------------------------------------------------ reward
    @torch.no_grad()
    def style_reward(self, amp_obs_pair: torch.Tensor) -> torch.Tensor:
        """Style reward [..., 1] of policy transitions [..., D] (raw, unnormalised)."""
        x = amp_obs_pair
        if x.shape[-1] != self.obs_dim:
            raise ValueError(f"transitions have {x.shape[-1]} features, the discriminator takes {self.obs_dim}")
        param = next(self.discriminator.parameters())
        d = self.logits(x.to(param))
        if self.loss_type == "lsq":
            r = torch.clamp(1 - 0.25 * (d - 1) ** 2, min=0.0)
        else:
            r = -torch.log(torch.clamp(1 - torch.sigmoid(d), min=self.bce_reward_floor))
        return (r * self.reward_scale).to(amp_obs_pair.dtype if amp_obs_pair.is_floating_point() else r.dtype)

    def add_style_reward(self, tensordict: TensorDictBase, obs_key: NestedKey | None = None) -> TensorDictBase:
        """Write `style_reward(tensordict[obs_key])` (default: the policy_observation key) under
        the style_reward key, in place; returns the tensordict."""
        x = tensordict.get(obs_key or self.tensor_keys.policy_observation)
        tensordict.set(self.tensor_keys.style_reward, self.style_reward(x))
        return tensordict


def combine_rewards(task_reward: torch.Tensor | None, style_reward: torch.Tensor, task_weight: float = 0.0,
                    style_weight: float = 1.0) -> torch.Tensor:
    """r = task_weight * r_task + style_weight * r_style (the jump task: style only)."""
    r = style_weight * style_reward
    if task_reward is not None and task_weight:
        r = r + task_weight * task_reward.reshape(style_reward.shape)
    return r
