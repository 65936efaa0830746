"""Training pieces without a training run: atomic checkpoints, RunningNorm, EpisodeTracker."""

from __future__ import annotations

import pytest
import torch
from tensordict import TensorDict

from bezlab.nn.normalization import RunningNorm
from bezlab.training import checkpoint
from bezlab.training.episodes import EpisodeTracker


# ---------------------------------------------------------------- checkpoint.save_atomic / load
def test_save_atomic_round_trips(tmp_path):
    obj = {"actor": {"w": torch.arange(6.0).reshape(2, 3)}, "frames": 4096, "iteration": 16,
           "final": True, "config": {"num_envs": 16, "algo": {"hidden": [32, 32]}}}
    path = checkpoint.save_atomic(obj, tmp_path / "sub" / "checkpoint.pt")  # creates the folder
    assert path == tmp_path / "sub" / "checkpoint.pt"
    assert [p.name for p in path.parent.iterdir()] == ["checkpoint.pt"]  # no temp file left
    for where in (path, path.parent):  # load takes the file or its run directory
        back = checkpoint.load(where)
        assert torch.equal(back["actor"]["w"], obj["actor"]["w"])
        assert {k: back[k] for k in ("frames", "iteration", "final", "config")} == \
               {k: obj[k] for k in ("frames", "iteration", "final", "config")}


def test_load_names_a_missing_checkpoint(tmp_path):
    with pytest.raises(FileNotFoundError, match="no checkpoint at"):
        checkpoint.load(tmp_path)


@pytest.mark.parametrize("error", [RuntimeError("disk full"), KeyboardInterrupt()])
def test_save_atomic_failing_midway_keeps_the_previous_checkpoint(tmp_path, monkeypatch, error):
    path = tmp_path / "checkpoint.pt"
    checkpoint.save_atomic({"frames": 256, "w": torch.ones(3)}, path)
    before = path.read_bytes()

    def broken_save(obj, f, *args, **kwargs):  # half a checkpoint reaches the file, then it fails
        f.write(b"PK\x03\x04 half a zip archive")
        f.flush()
        raise error

    monkeypatch.setattr(checkpoint.torch, "save", broken_save)
    with pytest.raises(type(error)):
        checkpoint.save_atomic({"frames": 512, "w": torch.zeros(3)}, path)
    monkeypatch.undo()

    assert [p.name for p in tmp_path.iterdir()] == ["checkpoint.pt"]  # the temp file is gone
    assert path.read_bytes() == before
    back = checkpoint.load(path)
    assert back["frames"] == 256 and torch.equal(back["w"], torch.ones(3))


def test_save_atomic_into_a_fresh_path_leaves_nothing_when_it_fails(tmp_path, monkeypatch):
    def broken_save(obj, f, *args, **kwargs):
        f.write(b"partial")
        raise OSError("no space left on device")

    monkeypatch.setattr(checkpoint.torch, "save", broken_save)
    with pytest.raises(OSError):
        checkpoint.save_atomic({"frames": 1}, tmp_path / "checkpoint.pt")
    assert list(tmp_path.iterdir()) == []


# ---------------------------------------------------------------- RunningNorm
A = torch.tensor([[1.0, -2.0, 10.0],
                  [3.0, 0.0, 12.0],
                  [2.0, 4.0, 11.0],
                  [6.0, 2.0, 9.0]])
B = torch.tensor([[[0.0, 1.0, 14.0],   # shaped like a collected batch [N=2, T=3, size]
                   [4.0, -1.0, 8.0],
                   [5.0, 3.0, 10.0]],
                  [[-1.0, 0.5, 13.0],
                   [2.0, -3.0, 12.0],
                   [7.0, 6.0, 7.0]]])


def test_running_norm_merges_batches_like_their_concatenation():
    norm = RunningNorm(3)
    norm.update(A)
    torch.testing.assert_close(norm.mean, A.mean(0))
    torch.testing.assert_close(norm.var, A.var(0, unbiased=False))
    norm.update(B)
    norm.update(torch.zeros(0, 3))  # an empty batch changes nothing
    both = torch.cat([A, B.reshape(-1, 3)])
    assert float(norm.count) == len(both) == 10
    torch.testing.assert_close(norm.mean, both.mean(0))
    torch.testing.assert_close(norm.var, both.var(0, unbiased=False))
    # by hand, the first column: 31 / 10 and the mean of the squares minus the squared mean
    col = [1, 3, 2, 6, 0, 4, 5, -1, 2, 7]
    assert norm.mean[0].item() == pytest.approx(sum(col) / 10)
    assert norm.var[0].item() == pytest.approx(sum(c * c for c in col) / 10 - (sum(col) / 10) ** 2)


def test_running_norm_normalises_to_zero_mean_unit_variance_and_clips():
    norm = RunningNorm(3)
    assert torch.allclose(norm(A), A.clamp(-5, 5), atol=1e-4)  # no statistics yet: ~identity, clipped
    norm.update(A)
    norm.update(B)
    both = torch.cat([A, B.reshape(-1, 3)])
    z = norm(both)
    torch.testing.assert_close(z.mean(0), torch.zeros(3), atol=1e-5, rtol=0)
    torch.testing.assert_close(z.var(0, unbiased=False), torch.ones(3), atol=1e-4, rtol=0)
    far = norm.mean + 100 * norm.var.sqrt()
    assert torch.allclose(norm(far[None]), torch.full((1, 3), 5.0))  # clipped to +-clip
    assert torch.allclose(norm(-far[None] + 2 * norm.mean), torch.full((1, 3), -5.0))


def test_running_norm_statistics_are_saved_with_the_module():
    norm = RunningNorm(3)
    norm.update(A)
    other = RunningNorm(3)
    other.load_state_dict(norm.state_dict())
    assert float(other.count) == 4
    torch.testing.assert_close(other(B), norm(B))


# ---------------------------------------------------------------- EpisodeTracker
def _batch(reward, terms, done):
    """A collected batch [N, T] as the collector gives it (only the keys the tracker reads)."""
    reward = torch.tensor(reward)
    n, t = reward.shape
    return TensorDict({"next": {
        "reward": reward[..., None],
        "reward_terms": {k: torch.tensor(v)[..., None] for k, v in terms.items()},
        "done": torch.tensor(done)[..., None],
    }}, batch_size=[n, t])


def test_episode_tracker_sums_episodes_across_batches():
    tracker = EpisodeTracker(2, ["alive", "velocity_forward"])
    first = _batch(
        reward=[[1.0, 2.0, 3.0, 4.0],
                [0.5, 0.5, 0.5, 0.5]],
        terms={"alive": [[1.0, 1.0, 1.0, 1.0],
                         [1.0, 1.0, 1.0, 1.0]],
               "velocity_forward": [[0.0, 1.0, 2.0, 3.0],
                                    [-0.5, -0.5, -0.5, -0.5]]},
        done=[[False, True, False, False],    # robot 0 ends an episode after two steps
              [False, False, False, False]])  # robot 1 runs on into the next batch
    out = tracker.update(first)
    assert out == {"episode/return": 3.0, "episode/alive": 2.0, "episode/velocity_forward": 1.0,
                   "episode/length": 2.0, "episode/count": 1}

    second = _batch(
        reward=[[10.0, 20.0, 30.0, 40.0],
                [1.0, 1.0, 100.0, 100.0]],
        terms={"alive": [[1.0, 1.0, 1.0, 1.0],
                         [1.0, 1.0, 1.0, 1.0]],
               "velocity_forward": [[4.0, 5.0, 6.0, 7.0],
                                    [0.0, 2.0, 50.0, 50.0]]},
        done=[[True, False, False, True],     # robot 0: 3+4+10 over 3 steps, then 20+30+40 over 3
              [False, True, False, False]])   # robot 1: 4 x 0.5 + 1 + 1 over 6 steps
    out = tracker.update(second)
    episodes = {"return": [17.0, 90.0, 4.0], "alive": [3.0, 3.0, 6.0],
                "velocity_forward": [2.0 + 3.0 + 4.0, 5.0 + 6.0 + 7.0, -2.0 + 0.0 + 2.0],
                "length": [3, 3, 6]}
    assert out["episode/count"] == 3
    for name, values in episodes.items():
        assert out[f"episode/{name}"] == pytest.approx(sum(values) / 3), name

    # the running sums now hold only robot 1's unfinished episode (100 + 100 over 2 steps)
    torch.testing.assert_close(tracker.sums, torch.tensor([[0.0, 0.0, 0.0], [200.0, 2.0, 100.0]]))
    assert tracker.lengths.tolist() == [0, 2]
    third = _batch(reward=[[0.0], [1.0]], terms={"alive": [[1.0], [1.0]], "velocity_forward": [[0.0], [0.0]]},
                   done=[[False], [True]])
    assert tracker.update(third) == {"episode/return": 201.0, "episode/alive": 3.0,
                                     "episode/velocity_forward": 100.0, "episode/length": 3.0,
                                     "episode/count": 1}


def test_episode_tracker_reports_nothing_until_an_episode_ends():
    tracker = EpisodeTracker(2, [])
    batch = _batch(reward=[[1.0, 1.0], [2.0, 2.0]], terms={}, done=[[False, False], [False, False]])
    assert tracker.update(batch) == {}
    assert tracker.sums.squeeze(-1).tolist() == [2.0, 4.0]


def test_episode_tracker_reports_which_termination_ended_the_episodes():
    tracker = EpisodeTracker(2, [], ["fall", "goal_reached"])
    batch = _batch(reward=[[1.0, 1.0, 1.0], [1.0, 1.0, 1.0]], terms={},
                   done=[[True, False, True],     # robot 0: a fall, then the time limit
                         [False, True, False]])   # robot 1: the goal
    batch["next", "termination_terms"] = TensorDict({
        "fall": torch.tensor([[True, False, False], [False, False, False]])[..., None],
        "goal_reached": torch.tensor([[False, False, False], [False, True, False]])[..., None],
    }, batch_size=[2, 3])
    out = tracker.update(batch)
    assert out["episode/count"] == 3
    assert out["episode/length"] == pytest.approx((1 + 2 + 2) / 3)
    assert out["episode/term_rate/fall"] == pytest.approx(1 / 3)
    assert out["episode/term_rate/goal_reached"] == pytest.approx(1 / 3)


@pytest.mark.parametrize("skill", ["kick", "walk"])  # a privileged critic (lin_vel, foot_contacts) / a plain one
def test_a_critic_widened_for_added_critic_terms_values_as_before(skill):
    from omegaconf import OmegaConf
    from tensordict.nn import InteractionType, set_interaction_type

    from bezlab import policies
    from bezlab.envs.factory import env_from_config
    from bezlab.nn.models import make_actor_critic
    from bezlab.training.warm_start import load_weights, widened_start

    start = checkpoint.load(str(policies.path(skill)))
    cfg = OmegaConf.create(start["config"])
    cfg.num_envs = 1
    old_privileged = env_from_config(cfg).privileged_dim
    cfg.task.critic_observations = dict(cfg.task.get("critic_observations") or {}, imu_accel={})
    env = env_from_config(cfg)
    assert env.privileged_dim == old_privileged + 3 and env.obs_dim == start["obs_dim"]
    actor, critic, _ = make_actor_critic(env.obs_dim, env.action_spec, cfg.algo, env.privileged_dim)
    _, old_critic, _ = make_actor_critic(env.obs_dim, env.action_spec, cfg.algo, old_privileged)
    load_weights(old_critic, start["critic"], skill)
    wide = widened_start(start, cfg, env.obs_dim, actor, critic)
    load_weights(actor, wide["actor"], f"{skill} widened")
    load_weights(critic, wide["critic"], f"{skill} widened")
    obs, privileged = torch.randn(64, env.obs_dim), torch.randn(64, old_privileged)
    old_in = TensorDict(observation=obs, batch_size=[64], **({"critic_observation": privileged} if old_privileged else {}))
    new_in = TensorDict(observation=obs, batch_size=[64],  # any acceleration at all
                        critic_observation=torch.cat([privileged, 5 * torch.randn(64, 3)], dim=-1))
    with torch.no_grad(), set_interaction_type(InteractionType.DETERMINISTIC):
        old_v, new_v = old_critic(old_in)["state_value"], critic(new_in)["state_value"]
    assert torch.allclose(new_v, old_v, atol=1e-5)
    assert not torch.allclose(old_v, old_v.mean())  # the values vary: the comparison reads them
    if old_privileged:  # a critic term put before the old ones is no addition: the critic starts fresh, as before
        cfg.task.critic_observations = {"imu_accel": {}, "lin_vel": {}, "foot_contacts": {}}
        assert widened_start(start, cfg, env.obs_dim, actor, critic) is start


@pytest.mark.parametrize("skill", ["walk", "kick"])  # a plain critic / a privileged one, its own inputs after the observation
def test_a_policy_widened_for_added_observation_terms_acts_as_before_whatever_they_read(skill):
    from omegaconf import OmegaConf
    from tensordict.nn import InteractionType, set_interaction_type

    from bezlab import policies
    from bezlab.envs.factory import env_from_config
    from bezlab.nn.models import make_actor_critic
    from bezlab.training.warm_start import load_weights, widened_start

    start = checkpoint.load(str(policies.path(skill)))
    cfg = OmegaConf.create(start["config"])
    cfg.task.observations["servo_error_history"] = {"steps": 2}
    cfg.num_envs = 1
    env = env_from_config(cfg)
    assert env.obs_dim == start["obs_dim"] + 36
    actor, critic, _ = make_actor_critic(env.obs_dim, env.action_spec, cfg.algo, env.privileged_dim)
    old_actor, old_critic, _ = make_actor_critic(start["obs_dim"], env.action_spec, cfg.algo, env.privileged_dim)
    load_weights(old_actor, start["actor"], skill)
    load_weights(old_critic, start["critic"], skill)
    wide = widened_start(start, cfg, env.obs_dim, actor, critic)
    load_weights(actor, wide["actor"], f"{skill} widened")
    load_weights(critic, wide["critic"], f"{skill} widened")
    obs = torch.randn(64, start["obs_dim"])
    wide_obs = torch.cat([obs, 3 * torch.randn(64, 36)], dim=-1)  # any history at all
    privileged = {"critic_observation": torch.randn(64, env.privileged_dim)} if env.privileged_dim else {}
    with torch.no_grad(), set_interaction_type(InteractionType.DETERMINISTIC):
        old = old_actor(TensorDict(observation=obs, batch_size=[64]))
        new = actor(TensorDict(observation=wide_obs, batch_size=[64]))
        assert torch.allclose(new["loc"], old["loc"], atol=1e-6) and torch.allclose(new["action"], old["action"], atol=1e-6)
        old_v = old_critic(TensorDict(observation=obs, batch_size=[64], **privileged))["state_value"]
        new_v = critic(TensorDict(observation=wide_obs, batch_size=[64], **privileged))["state_value"]
        assert torch.allclose(new_v, old_v, atol=1e-5) and not torch.allclose(old_v, old_v.mean())
    # a changed observation that is not an addition at the end is refused as before
    cfg.task.observations = {k: v for k, v in cfg.task.observations.items() if k != "ang_vel"}  # a term in the middle
    env = env_from_config(cfg)
    actor, critic, _ = make_actor_critic(env.obs_dim, env.action_spec, cfg.algo, env.privileged_dim)
    with pytest.raises(ValueError, match="do not fit this config"):
        load_weights(actor, widened_start(start, cfg, env.obs_dim, actor, critic)["actor"], skill)
