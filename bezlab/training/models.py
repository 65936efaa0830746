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
from torchrl.modules import MLP, ProbabilisticActor, TanhNormal, ValueOperator

from bezlab.training.normalization import RunningNorm

ACTIVATIONS = {"elu": nn.ELU, "relu": nn.ReLU, "tanh": nn.Tanh, "silu": nn.SiLU}


def _activation(name: str) -> type[nn.Module]:
    if name not in ACTIVATIONS:
        raise ValueError(f"algo.activation must be one of {list(ACTIVATIONS)}, got {name!r}")
    return ACTIVATIONS[name]


def _mlp(obs_dim: int, out: int, algo: Mapping) -> MLP:
    return MLP(in_features=obs_dim, out_features=out, num_cells=list(algo["hidden"]),
               activation_class=_activation(algo["activation"]))


def make_actor_critic(obs_dim: int, action_spec, algo: Mapping):
    """(actor, critic, norm): a tanh-squashed Gaussian policy whose std is a learned,
    state-independent parameter (rl_games' fixed_sigma) starting at `algo.init_std`, a value
    network, and the RunningNorm they share."""
    norm = RunningNorm(obs_dim)
    norm_module = TensorDictModule(norm, in_keys=["observation"], out_keys=["observation_norm"])
    act_dim = action_spec.shape[-1]
    body = _mlp(obs_dim, act_dim, algo)
    with torch.no_grad():  # small first actions: the policy starts near the ready pose
        last = [m for m in body.modules() if isinstance(m, nn.Linear)][-1]
        last.weight.mul_(float(algo.get("init_action_gain", 0.01)))
        last.bias.zero_()
    head = nn.Sequential(body, AddStateIndependentNormalScale(  # exp(parameter) is the std
        act_dim, scale_lb=1e-4, init_value=math.log(float(algo.get("init_std", 1.0)))))
    policy_net = TensorDictSequential(
        norm_module, TensorDictModule(head, in_keys=["observation_norm"], out_keys=["loc", "scale"]))
    actor = ProbabilisticActor(
        policy_net, in_keys=["loc", "scale"], spec=action_spec, distribution_class=TanhNormal,
        distribution_kwargs={"low": action_spec.space.low[0], "high": action_spec.space.high[0]},
        return_log_prob=True,
    )
    critic = TensorDictSequential(
        norm_module, ValueOperator(_mlp(obs_dim, 1, algo), in_keys=["observation_norm"]))
    return actor, critic, norm
