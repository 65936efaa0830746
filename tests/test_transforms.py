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
    from bezlab.motion.sampler import TransitionSampler

    env = bezlab.make_env("walk", 2, ["sim=thesis"], amp=True)
    sampler = TransitionSampler.from_env(env, ["walk"], seed=0)
    assert sampler.dt == pytest.approx(1 / 60) and sampler.observation_dim == 2 * env.observation_spec["amp_obs"].shape[-1]


def test_the_critic_group_reads_privileged_terms_the_policy_never_sees(tmp_path):
    from bezlab.envs.factory import compose_config
    from bezlab.train import train
    from bezlab.training import checkpoint

    privileged = ["+task.critic_observations.lin_vel={}", "+task.critic_observations.foot_contacts={}"]
    env = bezlab.make_env("walk", 2, privileged)
    plain = bezlab.make_env("walk", 2)
    assert env.privileged_dim == 3 + 8 and env.obs_dim == plain.obs_dim
    from torchrl.envs.utils import check_env_specs

    check_env_specs(env)
    out = env.step(env.reset().set("action", torch.zeros(2, 18)))["next"]
    torch.testing.assert_close(out["critic_observation"][:, :3], env.state.lin_vel)  # true velocity, no noise
    run = tmp_path / "run"
    train(compose_config("train", ["num_envs=4", "algo.horizon=8", "algo.minibatch=32", "algo.hidden=[8,8]",
                                   "frames=64", "eval.episodes=0", "record.steps=0", *privileged]), run)
    critic = checkpoint.load(run)["critic"]
    first = [v for k, v in critic.items() if k.endswith("weight")][0]
    assert first.shape[-1] == plain.obs_dim + 11
    assert float([v for k, v in critic.items() if k.endswith("count")][-1]) == 64  # its normaliser saw the batch


def test_amp_transition_pairs_match_the_rollouts_own_pairs():
    from torchrl.envs import TransformedEnv

    import bezlab
    from bezlab.envs.transforms import AMPTransitionPairs
    from bezlab.objectives.amp import transition_pairs

    env = TransformedEnv(bezlab.make_env("walk", 3, amp=True, seed=0), AMPTransitionPairs())
    rollout = env.rollout(6, break_when_any_done=False)
    pairs = rollout["next", "amp", "policy"]
    assert pairs.shape == (3, 6, 2 * rollout["amp_obs"].shape[-1])
    torch.testing.assert_close(pairs.reshape(-1, pairs.shape[-1]), transition_pairs(rollout, drop_unstable=False))
    check_env_specs(env)
    with pytest.raises(KeyError, match="amp=True"):
        TransformedEnv(bezlab.make_env("walk", 2), AMPTransitionPairs()).observation_spec
