"""Policy and value networks (thesis: MLPs 400-200-100) as TorchRL modules.

Both read "observation" through one shared `RunningNorm` (written to "observation_norm"), so
the normalisation statistics are part of the policy's state.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import torch
from tensordict.nn import AddStateIndependentNormalScale, TensorDictModule, TensorDictSequential
from torch import nn
from torchrl.envs import Compose, InitTracker, TransformedEnv
from torchrl.modules import MLP, LSTMModule, ProbabilisticActor, TanhNormal, ValueOperator

from bezlab.nn.normalization import RunningNorm

ACTIVATIONS = {"elu": nn.ELU, "relu": nn.ReLU, "tanh": nn.Tanh, "silu": nn.SiLU}


def _activation(name: str) -> type[nn.Module]:
    if name not in ACTIVATIONS:
        raise ValueError(f"algo.activation must be one of {list(ACTIVATIONS)}, got {name!r}")
    return ACTIVATIONS[name]


class Float32Linear(nn.Linear):
    """A linear layer that computes in float32 under autocast: the networks' output layers, so
    that a bfloat16 update (algo.update_precision) rounds the hidden layers' arithmetic, not the
    policy's mean (bf16 keeps 3 digits: a log-prob's error would grow as the std shrinks) nor the
    value (returns of hundreds would be rounded to whole units). A plain Linear otherwise."""

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        with torch.autocast(x.device.type, enabled=False):
            return nn.functional.linear(x.float(), self.weight, self.bias)


def mlp(obs_dim: int, out: int, algo: Mapping) -> MLP:
    """The MLP of `algo.hidden` and `algo.activation` that the actor and the critic are made of,
    its output layer a `Float32Linear`."""
    net = MLP(in_features=obs_dim, out_features=out, num_cells=list(algo["hidden"]),
              activation_class=_activation(algo["activation"]))
    net[-1].__class__ = Float32Linear  # the layer as initialised, its parameters and their names kept
    return net


def widen_observation(state: Mapping, module: nn.Module, old_dim: int, new_dim: int,
                      privileged: tuple[int, int] | None = None) -> dict:
    """`state` (of a network that read an observation of `old_dim` values) fitted to `module`,
    which reads `new_dim`: the observation terms added after the old ones get normaliser mean 0
    and variance 1 and zero input weights, so the widened network computes what the old one did
    and learns to use the new inputs from there. A privileged critic reads the observation, then
    its own inputs: `privileged` (old, new) widens those the same way, its added terms appended
    after its old ones. A tensor whose last axis held one of the two inputs or both (a
    normaliser's statistics, the first layer's weights) gets the new columns at the end of each
    block; the others must fit as they are."""
    blocks = [(old_dim, new_dim)] + ([privileged] if privileged else [])
    layouts = [blocks] + [[block] for block in blocks]  # the first layer reads both, a normaliser one
    own, out = module.state_dict(), {}
    for key, value in state.items():
        target = own.get(key)
        if target is not None and target.shape != value.shape and value.dim() in (1, 2) \
                and value.shape[:-1] == target.shape[:-1]:
            layout = next((lay for lay in layouts if sum(o for o, _ in lay) == value.shape[-1]
                           and sum(n for _, n in lay) == target.shape[-1]), None)
            if layout is not None:
                value = _with_new_columns(value, layout, 1.0 if key.endswith(".var") else 0.0)
        out[key] = value
    return out


def privileged_prefix(critic: nn.Module) -> str | None:
    """Where a privileged critic from `make_actor_critic` keeps its own inputs' normaliser in its
    state ("<prefix>mean", ...); None for a plain critic."""
    norm = getattr(critic, "extra_norms", {}).get("critic_observation")
    return None if norm is None else next(name for name, m in critic.named_modules() if m is norm) + "."


def privileged_from_plain(state: Mapping, critic: nn.Module) -> dict:
    """The state of a plain critic from `make_actor_critic` (normaliser, value network) fitted to
    the privileged `critic` made there, which reads its own inputs after the observation: the
    value network moves one place on, reads the new inputs at zero weight (it values every state
    as before), and the privileged normaliser starts as `critic` has it (mean 0, variance 1)."""
    own = critic.state_dict()
    norm_prefix = privileged_prefix(critic)
    value_op = next(m for m in critic.modules() if isinstance(m, ValueOperator))
    value = next(name for name, m in critic.named_modules() if m is value_op) + "."
    # the plain critic's value network sits where the privileged one has its normaliser's wrapper
    plain = norm_prefix.rsplit("module.", 1)[0]
    out = {key: v for key, v in own.items() if key.startswith(norm_prefix)}
    for key, v in state.items():
        out[value + key[len(plain):] if key.startswith(plain) else key] = v
    first = value + "module.0.weight"
    added = own[first].shape[-1] - out[first].shape[-1]
    out[first] = torch.cat([out[first], out[first].new_zeros(out[first].shape[0], added)], dim=-1)
    return out


def _with_new_columns(value: torch.Tensor, layout: list[tuple[int, int]], fill: float) -> torch.Tensor:
    """`value`'s last axis, read as blocks of the layout's old sizes, each block padded with
    `fill` to its new size."""
    parts, start = [], 0
    for old, new in layout:
        parts += [value[..., start:start + old], torch.full((*value.shape[:-1], new - old), fill, dtype=value.dtype)]
        start += old
    return torch.cat(parts, dim=-1)


class BoundedNormalScale(AddStateIndependentNormalScale):
    """The state-independent std, and the action mean before the tanh softly held inside ±bound:
    bound * tanh(loc / bound) (`algo.loc_bound`). Past |loc| ~7 a sampled action's tanh is 1 to
    float32 precision and PPO's update cannot recompute its log-prob (the collector took it at the
    pre-tanh sample): the kick and walk trainings that blew up (KL 0.3-15 per update at small
    learning rates, then a non-finite gradient) had joints at |loc| 9-29; inside 5 the round trip
    holds to a few hundredths. The saved parameter is the plain module's, so either loads."""

    def __init__(self, *args, bound: float, **kwargs):
        super().__init__(*args, **kwargs)
        self.bound = float(bound)

    def forward(self, loc: torch.Tensor, *others: torch.Tensor) -> tuple[torch.Tensor, ...]:
        return super().forward(self.bound * torch.tanh(loc / self.bound), *others)


def set_policy_std(actor: nn.Module, std: float) -> None:
    """Set the std of a policy from `make_actor_critic` (its state-independent scale) to `std`
    on every action, e.g. to fine-tune a pretrained policy near its deterministic behaviour."""
    scales = [m for m in actor.modules() if isinstance(m, AddStateIndependentNormalScale)]
    if len(scales) != 1:
        raise ValueError(f"expected one state-independent std in the policy, found {len(scales)}")
    with torch.no_grad():  # exp(parameter) is the std (the module's default "exp" mapping)
        scales[0].state_independent_scale.fill_(math.log(float(std)))


def make_actor_critic(obs_dim: int, action_spec, algo: Mapping, privileged_dim: int = 0):
    """(actor, critic, norm): a tanh-squashed Gaussian policy whose std is a learned,
    state-independent parameter (rl_games' fixed_sigma) starting at `algo.init_std`, a value
    network, and the RunningNorm they share. With `algo.lstm_hidden` the policy reads the
    observation through an LSTM (TorchRL's LSTMModule; the env needs `recurrent_env`). With
    `privileged_dim` (the env's `task.critic_observations`), the critic also reads
    "critic_observation" through its own RunningNorm (`critic.extra_norms`, updated by PPO)."""
    norm = RunningNorm(obs_dim)
    norm_module = TensorDictModule(norm, in_keys=["observation"], out_keys=["observation_norm"])
    act_dim = action_spec.shape[-1]
    lstm = None
    if algo.get("lstm_hidden"):
        lstm = LSTMModule(input_size=obs_dim, hidden_size=int(algo["lstm_hidden"]),
                          in_key="observation_norm", out_key="observation_memory")
    body = mlp(int(algo["lstm_hidden"]) if lstm else obs_dim, act_dim, algo)
    with torch.no_grad():  # small first actions: the policy starts near the ready pose
        last = [m for m in body.modules() if isinstance(m, nn.Linear)][-1]
        last.weight.mul_(float(algo.get("init_action_gain", 0.01)))
        last.bias.zero_()
    bound = algo.get("loc_bound")
    scale_kwargs = dict(scale_lb=1e-4, init_value=math.log(float(algo.get("init_std", 1.0))))  # exp(parameter) is the std
    head = nn.Sequential(body, BoundedNormalScale(act_dim, bound=bound, **scale_kwargs) if bound
                         else AddStateIndependentNormalScale(act_dim, **scale_kwargs))
    features = "observation_memory" if lstm else "observation_norm"
    policy_net = TensorDictSequential(
        norm_module, *([lstm] if lstm else []),
        TensorDictModule(head, in_keys=[features], out_keys=["loc", "scale"]))
    actor = ProbabilisticActor(
        policy_net, in_keys=["loc", "scale"], spec=action_spec, distribution_class=TanhNormal,
        distribution_kwargs={"low": action_spec.space.low[0], "high": action_spec.space.high[0]},
        return_log_prob=True,
    )
    if privileged_dim:
        privileged = RunningNorm(privileged_dim)
        critic = TensorDictSequential(
            norm_module, TensorDictModule(privileged, in_keys=["critic_observation"], out_keys=["critic_observation_norm"]),
            ValueOperator(mlp(obs_dim + privileged_dim, 1, algo), in_keys=["observation_norm", "critic_observation_norm"]))
        critic.extra_norms = {"critic_observation": privileged}
    else:
        critic = TensorDictSequential(
            norm_module, ValueOperator(mlp(obs_dim, 1, algo), in_keys=["observation_norm"]))
    return actor, critic, norm


def lstm_of(actor) -> LSTMModule | None:
    return next((m for m in actor.modules() if isinstance(m, LSTMModule)), None)


def recurrent_env(env, actor):
    """The env with what a recurrent policy needs (TorchRL's InitTracker and the LSTM's state
    primer), or the env itself for a feed-forward policy."""
    lstm = lstm_of(actor)
    if lstm is None:
        return env
    return TransformedEnv(env, Compose(InitTracker(), lstm.make_tensordict_primer()))
