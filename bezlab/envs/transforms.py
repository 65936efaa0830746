"""TorchRL transforms for BezEnv.

`RewardTermsSum`: TorchRL's `RewardSum` over the per-term rewards. BezEnv reports each reward
term's weighted value per step under ("reward_terms", <term>) as an observation entry (its one
reward is the sum, ("reward")), so `RewardSum` itself, which looks its in_keys up in the reward
spec, refuses them. This subclass reads their specs from the observation spec and writes each
episode's running sum under ("episode_reward_terms", <term>):

    env = TransformedEnv(bezlab.make_env("walk", 64), RewardTermsSum.of(base_env))
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from tensordict.utils import expand_as_right
from torchrl.data import Composite
from torchrl.envs.transforms import RewardSum


class RewardTermsSum(RewardSum):
    """Episode sums of ("reward_terms", t) for each term t, under ("episode_reward_terms", t)."""

    def __init__(self, terms: Sequence[str]):
        if not terms:
            raise ValueError("RewardTermsSum needs at least one reward term (the env has none active)")
        super().__init__(in_keys=[("reward_terms", t) for t in terms],
                         out_keys=[("episode_reward_terms", t) for t in terms])

    @classmethod
    def of(cls, env) -> RewardTermsSum:
        """Over every active reward term of a BezEnv."""
        return cls([t.name for t in env.reward_terms])

    def _term_spec(self, key):
        return self.parent.full_observation_spec[key]

    def _generate_episode_reward_spec(self) -> Composite:
        shape = self.parent.batch_size
        group = Composite({out[-1]: self._term_spec(key).clone() for key, out in zip(self.in_keys, self.out_keys)},
                          shape=shape)
        return Composite(episode_reward_terms=group, shape=shape)

    def _reset(self, tensordict, tensordict_reset):
        for in_key, reset_key, out_key in zip(self.in_keys, self.reset_keys, self.out_keys, strict=True):
            value = tensordict.get(out_key, default=None)
            if value is None:
                value = self._term_spec(in_key).zero()
            else:
                reset = tensordict.get(reset_key, None)  # no "_reset" entry: every robot resets
                reset = torch.ones(value.shape[:1], dtype=torch.bool) if reset is None else reset.reshape(-1)
                value = torch.where(expand_as_right(~reset, value), value, 0.0)
            tensordict_reset.set(out_key, value)
        return tensordict_reset
