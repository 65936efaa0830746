"""The bound on the policy's pre-tanh action mean: why it is needed, its value, and that PPO obeys it."""

from __future__ import annotations

import copy

import pytest
import torch
from tensordict import TensorDict
from tensordict.nn import TensorDictModule
from torchrl.data import Bounded
from torchrl.envs.utils import ExplorationType, set_exploration_type

from bezlab.envs.factory import compose_config, env_from_config
from bezlab.nn.models import make_actor_critic
from bezlab.objectives.bounds import ActionBoundLoss
from bezlab.objectives.ppo import PPO, LossExtension


def recomputed_log_prob_error(loc: float) -> float:
    """Mean |the collector's log-prob - the one PPO's update recomputes from the action| for a
    policy (std 0.12) whose first action's pre-tanh mean is `loc`."""
    cfg = compose_config("train", ["algo.hidden=[8]", "algo.init_std=0.12"])
    torch.manual_seed(0)
    actor, _, _ = make_actor_critic(3, Bounded(-torch.ones(2), torch.ones(2), (2,)), cfg.algo)
    with torch.no_grad():
        [m for m in actor.modules() if isinstance(m, torch.nn.Linear)][-1].bias[0] = loc
        td = TensorDict({"observation": torch.zeros(4096, 3)}, [4096])
        with set_exploration_type(ExplorationType.RANDOM):
            collected = actor(td)  # as the collector samples: log-prob of the pre-tanh sample
        again = actor.get_dist(td.select("observation")).log_prob(collected["action"])  # through atanh
    return float((again - collected["action_log_prob"]).abs().mean())


def test_a_saturated_actions_log_prob_survives_the_round_trip_inside_the_bound_only():
    assert recomputed_log_prob_error(4.0) < 1e-3  # bounds_loc's default: PPO's ratio starts at 1
    assert recomputed_log_prob_error(12.0) > 100.0  # where the diverged kick's joints drifted: noise


def constant_policy(loc: list[float]) -> TensorDictModule:
    layer = torch.nn.Linear(1, len(loc))
    with torch.no_grad():
        layer.weight.zero_()
        layer.bias.copy_(torch.tensor(loc))
    return TensorDictModule(layer, in_keys=["observation"], out_keys=["loc"])


def test_the_bounds_loss_has_its_hand_computed_value():
    td = TensorDict({"observation": torch.zeros(3, 1), "loc": torch.zeros(3, 3)}, [3])
    # loc (6, -5, 3) against the bound 4: excess (2, 1, 0), summed squares 5, times coef 0.1
    out = ActionBoundLoss(constant_policy([6.0, -5.0, 3.0]), bound=4.0, coef=0.1)(td)
    assert float(out["loss_bounds"].detach()) == pytest.approx(0.5)
    inside = ActionBoundLoss(constant_policy([3.9, -3.9, 0.0]), bound=4.0, coef=0.1)(td)
    assert float(inside["loss_bounds"].detach()) == 0.0
    with pytest.raises(ValueError, match="bounds_loss_coef must be > 0"):
        ActionBoundLoss(constant_policy([0.0]), coef=0.0)
    with pytest.raises(ValueError, match="bounds_loc must be > 0"):
        ActionBoundLoss(constant_policy([0.0]), bound=-1.0)


def test_ppo_with_the_bounds_loss_pulls_a_saturated_mean_back_toward_the_bound():
    cfg = compose_config("train", ["num_envs=8", "algo.horizon=8", "algo.minibatch=64", "algo.hidden=[32,32]",
                                   "algo.epochs=16", "algo.kl_target=null", "algo.lr=1e-2"])
    env = env_from_config(cfg, seed=0)
    torch.manual_seed(0)
    nets = make_actor_critic(env.obs_dim, env.action_spec, cfg.algo)
    last = [m for m in nets[0].modules() if isinstance(m, torch.nn.Linear)][-1]
    with torch.no_grad():
        last.bias[4] = 5.0  # one hip past the bound, as a drifting policy
        batch = env.rollout(8, nets[0], break_when_any_done=False)
    after = {}
    for coef in (0.0, 0.1):  # the same start and batch, with and without the loss
        actor, critic, norm = copy.deepcopy(nets)
        bounds = ActionBoundLoss(actor.module[0], bound=4.0, coef=0.1)
        metrics = PPO(actor, critic, norm, cfg.algo,
                      extensions=[LossExtension(bounds, "loss/bounds")] if coef else []).update(batch.clone())
        with torch.no_grad():
            after[coef] = float(actor.module[0](batch.reshape(-1).select("observation"))["loc"][:, 4].abs().max())
    assert metrics["loss/bounds"] > 0.0 and metrics["policy/loc_max"] > 4.5
    # one update's Adam steps move it a few tenths: back toward the bound with the loss, not without
    assert after[0.1] < 5.0 and after[0.1] < after[0.0] - 0.5, after
