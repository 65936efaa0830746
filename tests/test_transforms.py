"""TorchRL transforms over BezEnv: per-term episode sums with TorchRL's RewardSum machinery."""

import pytest
import torch
from torchrl.envs import TransformedEnv
from torchrl.envs.utils import check_env_specs

import bezlab
from bezlab.envs.transforms import RewardTermsSum


def test_reward_terms_sum_is_each_terms_episode_sum_and_restarts_at_reset():
    base = bezlab.make_env("walk", 3, ["task.episode_length_s=0.1"], seed=0)  # 12 steps an episode
    env = TransformedEnv(base, RewardTermsSum.of(base))
    check_env_specs(env)
    td = env.rollout(30, break_when_any_done=False)  # two resets on the way
    for term in base.reward_terms:
        step = td["next", "reward_terms", term.name][..., 0]
        got = td["next", "episode_reward_terms", term.name][..., 0]
        expected = torch.cat([step[:, :12].cumsum(1), step[:, 12:24].cumsum(1), step[:, 24:].cumsum(1)], 1)
        torch.testing.assert_close(got, expected, rtol=1e-5, atol=1e-5)
    assert td["next", "episode_reward_terms", "alive"][0, 11, 0] == pytest.approx(12 * 0.5)


def test_reward_terms_sum_needs_a_term():
    with pytest.raises(ValueError, match="at least one reward term"):
        RewardTermsSum.of(bezlab.make_env("jump", 2))


def test_transition_sampler_from_env_runs_at_the_env_rate():
    from bezlab.amp.clip import TransitionSampler

    env = bezlab.make_env("walk", 2, ["sim=thesis"], amp=True)
    sampler = TransitionSampler.from_env(env, ["walk"], seed=0)
    assert sampler.dt == pytest.approx(1 / 60) and sampler.observation_dim == 2 * env.observation_spec["amp_obs"].shape[-1]
