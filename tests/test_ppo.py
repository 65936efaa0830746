"""The PPO object: a critic warm-up leaves the actor as it was while the critic learns, and a
run started from a shipped policy (init_from=policy:<name>) keeps its actor under a fresh critic,
and one started from a run's checkpoint can keep its Adam moments (algo.init_from_optim)."""

from __future__ import annotations

import pytest
import torch

from bezlab import policies
from bezlab.envs.factory import compose_config, env_from_config
from bezlab.nn.models import make_actor_critic
from bezlab.objectives.ppo import PPO
from bezlab.train import train
from bezlab.training import checkpoint
from bezlab.training.warm_start import warm_start_optimizer


def weights(module: torch.nn.Module) -> dict[str, torch.Tensor]:
    """The trainable parameters (the observation normaliser's running statistics left out)."""
    return {k: v.detach().clone() for k, v in module.named_parameters()}


def changed(before: dict, after: dict) -> bool:
    return any(not torch.equal(before[k], after[k]) for k in before)


def rollout(env, actor):
    with torch.no_grad():
        return env.rollout(8, actor, break_when_any_done=False)  # [robots, steps]


def test_critic_warmup_trains_the_critic_only_then_both():
    cfg = compose_config("train", ["num_envs=8", "algo.horizon=8", "algo.minibatch=64", "algo.hidden=[16,16]",
                                   "algo.critic_warmup=1"])
    env = env_from_config(cfg, seed=0)
    actor, critic, norm = make_actor_critic(env.obs_dim, env.action_spec, cfg.algo)
    ppo = PPO(actor, critic, norm, cfg.algo)
    lr = ppo.optim.param_groups[0]["lr"]
    a0, c0, n0 = weights(actor), weights(critic), {k: v.clone() for k, v in norm.state_dict().items()}
    ppo.update(rollout(env, actor))
    a1, c1 = weights(actor), weights(critic)
    assert not changed(a0, a1) and changed(c0, c1)
    assert not changed(n0, norm.state_dict())  # the policy's normaliser too: the policy acts as before
    assert ppo.optim.param_groups[0]["lr"] == lr  # no KL to adapt to while the actor stands still
    ppo.update(rollout(env, actor))
    assert changed(a1, weights(actor)) and changed(n0, norm.state_dict())


def test_init_from_a_shipped_policy_keeps_its_actor_under_a_fresh_critic(tmp_path):
    shipped = checkpoint.load(policies.path("walk"))
    cfg = compose_config("train", [*shipped["overrides"], "num_envs=8", "algo.horizon=8", "frames=128",
                                   "init_from=policy:walk", "algo.critic_warmup=100", "eval.episodes=0",
                                   "record.steps=0"])
    train(cfg, tmp_path)
    actor = checkpoint.load(tmp_path)["actor"]  # weights and normaliser: the policy acts as shipped
    assert actor.keys() == shipped["actor"].keys()
    assert all(torch.equal(actor[k], shipped["actor"][k]) for k in actor)


def test_init_from_a_policy_whose_critic_does_not_fit_keeps_the_actor_under_a_fresh_critic(tmp_path):
    # policy:walk ships with a critic of the policy's observation; a privileged group changes its input
    shipped = checkpoint.load(policies.path("walk"))
    assert "critic" in shipped and not shipped["config"]["task"].get("critic_observations")
    cfg = compose_config("train", [*shipped["overrides"], "num_envs=8", "algo.horizon=8", "frames=128",
                                   "init_from=policy:walk", "+task.critic_observations.lin_vel={}",
                                   "algo.critic_warmup=100", "eval.episodes=0", "record.steps=0"])
    train(cfg, tmp_path)
    saved = checkpoint.load(tmp_path)
    assert all(torch.equal(saved["actor"][k], shipped["actor"][k]) for k in shipped["actor"])
    assert saved["critic"].keys() != shipped["critic"].keys() or any(
        saved["critic"][k].shape != shipped["critic"][k].shape for k in shipped["critic"])


def test_init_from_std_resets_the_exploration_of_the_policy_it_starts_from(tmp_path):
    shipped = checkpoint.load(policies.path("walk"))
    saved = [v for k, v in shipped["actor"].items() if k.endswith("state_independent_scale")]
    assert len(saved) == 1 and saved[0].exp().min() > 0.1  # the shipped walk explores with std 0.14-0.27, well over 0.05
    cfg = compose_config("train", [*shipped["overrides"], "num_envs=8", "algo.horizon=8", "frames=128",
                                   "init_from=policy:walk", "algo.init_from_std=0.05", "algo.critic_warmup=100",
                                   "eval.episodes=0", "record.steps=0"])
    train(cfg, tmp_path)
    saved = checkpoint.load(tmp_path)["actor"]
    env = env_from_config(cfg, seed=0)
    actor, _, _ = make_actor_critic(env.obs_dim, env.action_spec, cfg.algo)
    actor.load_state_dict(saved)
    with torch.no_grad():
        out = actor(env.reset())
    assert torch.allclose(out["scale"], torch.full_like(out["scale"], 0.05))  # every action, every robot
    linear = [k for k in shipped["actor"] if k.endswith("weight")]
    assert all(torch.equal(saved[k], shipped["actor"][k]) for k in linear)


def adam_steps(saved_optim: dict) -> float:
    return float(next(iter(saved_optim["state"].values()))["step"])


def test_init_from_optim_carries_adams_moments_across_a_warm_start(tmp_path):
    tiny = ["num_envs=8", "algo.horizon=8", "algo.minibatch=64", "algo.hidden=[16,16]", "eval.episodes=0",
            "record.steps=0"]
    train(compose_config("train", [*tiny, "frames=128"]), tmp_path / "a")  # two updates
    first = checkpoint.load(tmp_path / "a")
    steps_a = adam_steps(first["optim"])
    assert steps_a > 0
    cfg = compose_config("train", [*tiny, "frames=64", f"init_from={tmp_path / 'a' / 'checkpoint.pt'}",
                                   "algo.init_from_optim=true", "algo.lr=1e-5"])
    train(cfg, tmp_path / "b")  # one update, from a's moments: the step count goes on from a's
    steps_b = adam_steps(checkpoint.load(tmp_path / "b")["optim"])
    assert steps_b == steps_a + steps_a / 2
    train(compose_config("train", [*tiny, "frames=64", f"init_from={tmp_path / 'a' / 'checkpoint.pt'}"]),
          tmp_path / "c")  # the default: a fresh Adam
    assert adam_steps(checkpoint.load(tmp_path / "c")["optim"]) == steps_a / 2


def test_init_from_optim_keeps_this_runs_lr_and_refuses_what_does_not_fit():
    cfg = compose_config("train", ["num_envs=8", "algo.horizon=8", "algo.minibatch=64", "algo.hidden=[16,16]"])
    env = env_from_config(cfg, seed=0)
    ppo = PPO(*make_actor_critic(env.obs_dim, env.action_spec, cfg.algo), cfg.algo)
    ppo.update(rollout(env, ppo.actor))
    saved = {"optim": ppo.optim.state_dict()}
    cfg.algo.lr = 1e-5
    again = PPO(*make_actor_critic(env.obs_dim, env.action_spec, cfg.algo), cfg.algo)
    warm_start_optimizer(again.optim, saved, "init_from=x")
    assert all(g["lr"] == 1e-5 for g in again.optim.param_groups)
    moments = [again.optim.state[p]["exp_avg"] for g in again.optim.param_groups for p in g["params"]]
    kept = [ppo.optim.state[p]["exp_avg"] for g in ppo.optim.param_groups for p in g["params"]]
    assert all(torch.equal(a, b) for a, b in zip(moments, kept))
    cfg.algo.hidden = [8, 8]
    other = PPO(*make_actor_critic(env.obs_dim, env.action_spec, cfg.algo), cfg.algo)
    with pytest.raises(ValueError, match="does not fit this run's parameters"):
        warm_start_optimizer(other.optim, saved, "init_from=x")


def test_a_zero_entropy_weight_computes_no_entropy_term():
    cfg = compose_config("train", ["num_envs=8", "algo.horizon=8", "algo.minibatch=64", "algo.hidden=[16,16]"])
    env = env_from_config(cfg, seed=0)
    actor, critic, norm = make_actor_critic(env.obs_dim, env.action_spec, cfg.algo)
    batch = rollout(env, actor)
    for coef, has_term in ((0.0, False), (0.01, True)):
        cfg.algo.entropy_coef = coef
        ppo = PPO(actor, critic, norm, cfg.algo)
        data = batch.clone()
        ppo.advantage(data)
        out = ppo.loss(data.reshape(-1))
        assert ("loss_entropy" in out.keys()) is has_term  # weight 0: not even estimated
    before = weights(actor)
    cfg.algo.entropy_coef = 0.0
    PPO(actor, critic, norm, cfg.algo).update(batch.clone())
    assert changed(before, weights(actor))  # and the policy still learns without it


def test_per_network_clipping_keeps_a_huge_critic_gradient_from_shrinking_the_actors():
    grads = {}
    for mode in ("joint", "per_network"):
        cfg = compose_config("train", ["num_envs=4", "algo.hidden=[8,8]", f"algo.clip_grad={mode}"])
        env = env_from_config(cfg, seed=0)
        actor, critic, norm = make_actor_critic(env.obs_dim, env.action_spec, cfg.algo)
        ppo = PPO(actor, critic, norm, cfg.algo)
        critic_ids = {id(p) for p in ppo.loss.critic_network_params.values(True, True)}
        assert sum(len(g) for g in ppo._clip_groups) == len(list(ppo.loss.parameters()))
        actor_params = [p for p in ppo.loss.parameters() if id(p) not in critic_ids]
        for p in ppo.loss.parameters():  # the actor's gradient norm well under 1, the critic's 1e3 per entry
            p.grad = torch.full_like(p, 1e3 if id(p) in critic_ids else 1e-4)
        before = torch.cat([p.grad.flatten() for p in actor_params]).norm()
        assert float(ppo.clip_gradients()) > 1e3
        grads[mode] = float(torch.cat([p.grad.flatten() for p in actor_params]).norm() / before)
    assert grads["per_network"] == 1.0 and grads["joint"] < 1e-4  # joint: scaled with the critic's norm


def test_clip_grad_names_its_allowed_values():
    import pytest

    from bezlab.schema import check_train

    with pytest.raises(ValueError, match=r"algo.clip_grad must be one of \['joint', 'per_network'\]"):
        check_train(compose_config("train", ["algo.clip_grad=each"]))
    cfg = compose_config("train", ["num_envs=2", "algo.hidden=[8,8]", "algo.clip_grad=each"])  # unchecked
    env = env_from_config(cfg, seed=0)
    with pytest.raises(ValueError, match=r"algo.clip_grad must be one of \['joint', 'per_network'\]"):
        PPO(*make_actor_critic(env.obs_dim, env.action_spec, cfg.algo), cfg.algo)


def test_the_one_pass_values_give_torchrls_two_pass_advantages_across_resets():
    from torchrl.objectives.value import GAE

    torch.manual_seed(0)
    cfg = compose_config("train", ["num_envs=8", "task.episode_length_s=0.2", "algo.hidden=[16,16]"])
    env = env_from_config(cfg, seed=0)
    actor, critic, norm = make_actor_critic(env.obs_dim, env.action_spec, cfg.algo)
    with torch.no_grad():
        batch = env.rollout(30, actor, break_when_any_done=False)  # episodes end inside the batch
    assert batch["next", "done"][:, :-1].any()
    ours, workers, theirs = batch.clone(), batch.clone().reshape(2, 4, -1), batch.clone()
    ppo = PPO(actor, critic, norm, cfg.algo)
    ppo.advantage(ours)
    ppo.advantage(workers)  # [workers, robots, T], as a multisync collector's batch
    GAE(gamma=cfg.algo.gamma, lmbda=cfg.algo.lmbda, value_network=critic)(theirs)  # s_t and s_t+1 apart
    for key in ("advantage", "value_target"):
        assert torch.allclose(ours[key], theirs[key], atol=1e-5)
        assert torch.allclose(workers[key].reshape(8, -1, 1), theirs[key], atol=1e-5)


def test_minibatches_cover_every_row_once_and_a_whole_batch_minibatch_is_the_batch():
    from tensordict import TensorDict

    from bezlab.objectives.ppo import minibatches

    data = TensorDict({"x": torch.arange(10.0)}, batch_size=[10])
    torch.manual_seed(0)
    parts = list(minibatches(data, 4))
    assert [len(p) for p in parts] == [4, 4, 2]
    assert sorted(torch.cat([p["x"] for p in parts]).tolist()) == list(range(10))
    for rows in (10, 20):
        (whole,) = minibatches(data, rows)
        assert torch.equal(whole["x"], data["x"])  # in order: no gather
        whole["advantage"] = torch.zeros(10)  # the loss writes into its minibatch...
        assert "advantage" not in data.keys()  # ...not into the batch


def test_a_bfloat16_update_computes_the_float32_loss_and_gradient():
    """algo.update_precision=bfloat16: the loss's matmuls run in bf16 (the losses differ from
    float32's, slightly) and its gradient points where float32's does."""
    import copy

    cfg = compose_config("train", ["num_envs=16", "algo.horizon=16", "algo.minibatch=256", "algo.hidden=[64,64]",
                                   "algo.epochs=1"])
    env = env_from_config(cfg, seed=0)
    actor, critic, norm = make_actor_critic(env.obs_dim, env.action_spec, cfg.algo)
    batch = rollout(env, actor)
    losses, grads = {}, {}
    for precision in ("float32", "bfloat16"):
        a, c, n = copy.deepcopy(actor), copy.deepcopy(critic), copy.deepcopy(norm)
        cfg.algo.update_precision = precision
        ppo = PPO(a, c, n, cfg.algo)
        assert ppo.autocast == (torch.bfloat16 if precision == "bfloat16" else None)
        ppo.optim.step = lambda: None  # keep the weights: compare one gradient on the same batch
        out = ppo.update(batch.clone())  # one epoch, one minibatch: the whole batch
        losses[precision] = (out["loss/objective"], out["loss/critic"])
        grads[precision] = torch.cat([p.grad.flatten() for p in ppo.loss.parameters() if p.grad is not None])
    assert losses["float32"] != losses["bfloat16"]  # the arithmetic did run in bf16
    for f32, b16 in zip(losses["float32"], losses["bfloat16"]):
        assert abs(b16 - f32) <= 0.02 * abs(f32) + 1e-3
    cosine = torch.nn.functional.cosine_similarity(grads["float32"], grads["bfloat16"], dim=0)
    assert cosine > 0.99, float(cosine)


def test_update_precision_names_its_allowed_values():
    import pytest

    from bezlab.objectives.ppo import update_dtype
    from bezlab.schema import check_train

    with pytest.raises(ValueError, match=r"algo.update_precision must be one of \['float32', 'bfloat16', 'auto'\]"):
        check_train(compose_config("train", ["algo.update_precision=fp16"]))
    with pytest.raises(ValueError, match="update_precision=bfloat16 is for the CPU update"):
        update_dtype("bfloat16", "cuda")
    assert update_dtype("float32", "cpu") is None and update_dtype("auto", "cuda") is None


def test_a_bfloat16_update_starts_from_a_ratio_of_one():
    """The update takes its ratio against log-probs recomputed in its own (bf16) arithmetic: with
    no step (lr 0) the KL is exactly 0, where against the collector's float32 log-probs a
    small-std policy would read rounding as a policy change."""
    from bezlab.nn.models import set_policy_std
    from torchrl.envs.utils import ExplorationType, set_exploration_type

    cfg = compose_config("train", ["num_envs=16", "algo.hidden=[64,64]", "algo.epochs=1", "algo.lr=0.0",
                                   "algo.kl_target=null", "algo.update_precision=bfloat16"])
    env = env_from_config(cfg, seed=0)
    actor, critic, norm = make_actor_critic(env.obs_dim, env.action_spec, cfg.algo)
    with torch.no_grad():  # a policy far from its initial near-zero output layer, with a small std
        for p in actor.parameters():
            p.add_(0.3 * torch.randn_like(p))
    set_policy_std(actor, 0.05)
    with set_exploration_type(ExplorationType.RANDOM):
        batch = rollout(env, actor)
    ppo = PPO(actor, critic, norm, cfg.algo)
    ppo.norm.update = lambda x: None  # keep the normaliser the batch was collected with
    assert ppo.update(batch.clone())["kl"] == 0.0
    ppo.behaviour_log_prob = lambda data: None  # against the collector's float32 log-probs
    assert abs(ppo.update(batch.clone())["kl"]) > 1e-4
