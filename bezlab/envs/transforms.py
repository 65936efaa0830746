"""TorchRL transforms for BezEnv.

`RewardTermsSum`: TorchRL's `RewardSum` over the per-term rewards. BezEnv reports each reward
term's weighted value per step under ("reward_terms", <term>) as an observation entry (its one
reward is the sum, ("reward")), so `RewardSum` itself, which looks its in_keys up in the reward
spec, refuses them. This subclass reads their specs from the observation spec and writes each
episode's running sum under ("episode_reward_terms", <term>):

    env = TransformedEnv(bezlab.make_env("walk", 64), RewardTermsSum.of(base_env))

`AMPTransitionPairs`: each step's AMP transition (amp_obs_t, amp_obs_t+1), [N, 2 D], written
under ("next", "amp", "policy") beside the reward, the key `AMPDiscriminatorLoss` reads. A step
flagged ("next", "unstable") spans a reset of a blown-up robot: drop those rows.

    env = TransformedEnv(bezlab.make_env("walk", 64, amp=True), AMPTransitionPairs())
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from tensordict.utils import expand_as_right
from torchrl.data import Composite
from torchrl.data import Unbounded
from torchrl.envs.transforms import RewardSum, Transform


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
                reset = (torch.ones(value.shape[:1], dtype=torch.bool, device=value.device) if reset is None
                         else reset.reshape(-1))
                value = torch.where(expand_as_right(~reset, value), value, 0.0)
            tensordict_reset.set(out_key, value)
        return tensordict_reset


class AMPTransitionPairs(Transform):
    """("next", "amp", "policy") = cat(amp_obs_t, amp_obs_t+1) on every step."""

    def __init__(self, in_key="amp_obs", out_key=("amp", "policy")):
        super().__init__(in_keys=[in_key], out_keys=[out_key])

    def _step(self, tensordict, next_tensordict):
        now, nxt = tensordict.get(self.in_keys[0]), next_tensordict.get(self.in_keys[0])
        next_tensordict.set(self.out_keys[0], torch.cat([now, nxt], -1))
        return next_tensordict

    def _reset(self, tensordict, tensordict_reset):
        # the key exists from the reset on (specs say so); there it is the first observation
        # paired with itself, a placeholder that no step's ("next", ...) ever carries
        obs = tensordict_reset.get(self.in_keys[0])
        tensordict_reset.set(self.out_keys[0], torch.cat([obs, obs], -1))
        return tensordict_reset

    def transform_observation_spec(self, observation_spec):
        if self.in_keys[0] not in observation_spec.keys(True):
            raise KeyError(f"AMPTransitionPairs needs {self.in_keys[0]!r} in the observations: make the env "
                           "with amp=True (task.amp_observation)")
        obs = observation_spec[self.in_keys[0]]
        observation_spec[self.out_keys[0]] = Unbounded((*obs.shape[:-1], 2 * obs.shape[-1]), dtype=obs.dtype)
        return observation_spec
