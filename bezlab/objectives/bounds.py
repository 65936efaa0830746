"""A bound on the policy's action mean before the tanh (rl_games' `bounds_loss_coef`, which the
thesis's configs set to 0.001), so that the log-prob of a saturated action can be recomputed:

    loss_bounds = coef * mean_i sum_j relu(|loc_ij| - bound)^2

Why: the collector's log-prob of a TanhNormal action is taken at the pre-tanh sample x itself,
but PPO's update recomputes it from the squashed action, through atanh. In float32 tanh(x) is
1 - 6e-8 or exactly 1 for x beyond about 8, so atanh gives back a different x (the clamp's
8.3 where x was 24), and the recomputed log-prob is off by thousands: the update's ratio and
gradient are noise. A kick whose loc drifted to 25 on two arm joints (18 of 4096 x 18 actions
past 8) read log-probs off by 220 on average; its KL sat at 0.3-0.9 per update at the 1e-5
learning-rate floor, and then its gradient norm overflowed. Inside |loc| <= 4 (tanh 0.9993)
the round trip holds to 1e-4 at any std the policy uses, and the bound costs nothing there.

    loss = ActionBoundLoss(actor.module[0], bound=4.0, coef=0.01)
    ppo = PPO(actor, critic, norm, algo, extensions=[LossExtension(loss, "loss/bounds")])
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
from tensordict import TensorDict, TensorDictBase
from tensordict.utils import NestedKey
from torchrl.objectives import LossModule


class ActionBoundLoss(LossModule):
    """The squared excess of the policy's pre-tanh action mean over ±bound, summed over actions."""

    @dataclass
    class _AcceptedKeys:
        """Tensordict keys this loss reads (change them with `set_keys`).

        Attributes:
            loc: the policy network's action mean (before the tanh) [..., A]. Default "loc".
        """

        loc: NestedKey = "loc"

    tensor_keys: _AcceptedKeys
    default_keys = _AcceptedKeys

    def __init__(self, policy_net, bound: float = 4.0, coef: float = 0.01):
        super().__init__()
        self.bound, self.coef = float(bound), float(coef)
        if not self.coef > 0.0:
            raise ValueError(f"algo.bounds_loss_coef must be > 0 for a bounds loss (0 switches it off), got {coef}")
        if not self.bound > 0.0:
            raise ValueError(f"algo.bounds_loc must be > 0, got {bound}")
        self.policy_net = policy_net

    def forward(self, tensordict: TensorDictBase) -> TensorDict:
        # the policy's inputs only (a recurrent policy's state too), not the collected loc
        loc = self.policy_net(tensordict.select(*self.policy_net.in_keys, strict=False))[self.tensor_keys.loc]
        excess = (loc.abs() - self.bound).clamp_min(0.0)
        return TensorDict({"loss_bounds": self.coef * excess.pow(2).sum(-1).mean()}, [])
