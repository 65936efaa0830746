"""A mirror-symmetry loss (Yu, Turk and Liu 2018): the policy in a left-right mirrored state
should take the mirrored action,

    loss_symmetry = coef * mean_i,j ( mu(M_o s)_j - (M_a mu(s))_j )^2,   mu = tanh(loc)

where `mu` is the policy's mean action in [-1, 1] (its TanhNormal's `loc` squashed: a joint at
its bound counts as there whatever its `loc`, and tanh commutes with a mirror's signed
permutations), M_o and M_a are the env's mirror maps (`BezEnv.mirror_maps()`: the mirrored x is
`sign * x[..., index]`), and j runs over the actions that move a joint (`action_mask`: a frozen
joint's action is never applied). Both sides carry gradient.

The loss makes the policy equivariant, not its gait symmetric: an equivariant policy may still
run a lopsided limit cycle whose mirror image it never visits (fine-tuned into the thesis-physics
walk, it kept the same joints at the same bounds; learnt with it from scratch, the default walk
holds no joint at a bound on more than 1 % of its leg steps).

    maps = env.mirror_maps()
    loss = SymmetryLoss(policy_net, maps["observation"], maps["action"], coef=0.5, action_mask=env.free_joints)
    out = loss(minibatch)                     # TensorDict with loss_symmetry
    ppo = PPO(actor, critic, norm, algo, extensions=[Symmetry(loss)])   # added to PPO's loss

`policy_net` maps ("observation") to ("loc"): for `make_actor_critic`'s actor, `actor.module[0]`
(normaliser and MLP). A recurrent policy is not supported (its state would need mirroring too).
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
from tensordict import TensorDict, TensorDictBase
from tensordict.utils import NestedKey
from torchrl.objectives import LossModule


class SymmetryLoss(LossModule):
    """The squared gap between the policy's mean action in the mirrored state and its mirrored mean action."""

    @dataclass
    class _AcceptedKeys:
        """Tensordict keys this loss reads (change them with `set_keys`).

        Attributes:
            observation: the policy's input, unnormalised [..., D]. Default "observation".
            loc: the policy network's action mean (before the tanh) [..., A]. Default "loc".
        """

        observation: NestedKey = "observation"
        loc: NestedKey = "loc"

    tensor_keys: _AcceptedKeys
    default_keys = _AcceptedKeys

    def __init__(self, policy_net, observation_mirror: tuple[torch.Tensor, torch.Tensor],
                 action_mirror: tuple[torch.Tensor, torch.Tensor], coef: float = 1.0,
                 action_mask: torch.Tensor | None = None):
        super().__init__()
        coef = float(coef)
        if not coef > 0.0:
            raise ValueError(f"algo.symmetry_coef must be > 0 for a symmetry loss (0 switches it off), got {coef}")
        for what, (index, sign) in (("observation", observation_mirror), ("action", action_mirror)):
            if index.shape != sign.shape or index.ndim != 1:
                raise ValueError(f"the {what} mirror needs an index and a sign of one shape [D], got "
                                 f"{tuple(index.shape)} and {tuple(sign.shape)}")
            if sorted(index.tolist()) != list(range(len(index))):
                raise ValueError(f"the {what} mirror's index is not a permutation of 0..{len(index) - 1}")
        self.policy_net, self.coef = policy_net, coef
        self.register_buffer("obs_index", observation_mirror[0].long())
        self.register_buffer("obs_sign", observation_mirror[1].float())
        self.register_buffer("act_index", action_mirror[0].long())
        self.register_buffer("act_sign", action_mirror[1].float())
        mask = torch.ones(len(action_mirror[0]), dtype=torch.bool) if action_mask is None else action_mask.bool()
        if mask.shape != action_mirror[0].shape or not mask.any():
            raise ValueError(f"action_mask must be [{len(action_mirror[0])}] booleans with one true at least")
        self.register_buffer("act_mask", mask.to(action_mirror[0].device))

    def mean_action(self, observation: torch.Tensor) -> torch.Tensor:
        """The policy's mean action tanh(loc) in [-1, 1] for raw observations [..., D]."""
        td = TensorDict({self.tensor_keys.observation: observation}, observation.shape[:-1])
        return torch.tanh(self.policy_net(td)[self.tensor_keys.loc])

    def gap(self, observation: torch.Tensor) -> torch.Tensor:
        """mu(M_o s) - M_a mu(s) for raw observations [..., D]: [..., A], every action (masked or not)."""
        mu = self.mean_action(observation)
        return self.mean_action(self.obs_sign * observation[..., self.obs_index]) - self.act_sign * mu[..., self.act_index]

    def forward(self, tensordict: TensorDictBase) -> TensorDict:
        gap = self.gap(tensordict.get(self.tensor_keys.observation))[..., self.act_mask]
        return TensorDict({"loss_symmetry": self.coef * gap.pow(2).mean()}, [])


class Symmetry:
    """`SymmetryLoss` as a `bezlab.objectives.ppo.PPO` extension: its `policy_loss(minibatch)` entries
    are summed into PPO's loss on every minibatch (not during a critic warm-up)."""

    def __init__(self, loss: SymmetryLoss):
        self.symmetry = loss
        self._last = 0.0

    def shape_reward(self, batch: TensorDictBase) -> dict[str, float]:
        return {}

    def policy_loss(self, minibatch: TensorDictBase) -> dict[str, torch.Tensor]:
        out = self.symmetry(minibatch)
        self._last = float(out["loss_symmetry"].detach())
        return dict(out.items())

    def update(self) -> dict[str, float]:
        return {"loss/symmetry": self._last}

    def state_dict(self) -> dict:
        return {}

    def load_state_dict(self, state: dict) -> None:
        pass
