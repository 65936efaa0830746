import math

import pytest
import torch
import torch.nn.functional as F
from tensordict import TensorDict
from torch import nn

from bezlab.objectives.amp import (AMPDiscriminatorLoss, combine_rewards, make_discriminator,
                                   make_policy_replay_buffer, transition_pairs)


def linear_disc(weight, bias):
    lin = nn.Linear(len(weight), 1)
    with torch.no_grad():
        lin.weight.copy_(torch.tensor([weight]))
        lin.bias.fill_(bias)
    return lin


def batch(loss, e, p):
    return loss.make_batch(e, p)


def test_lsq_loss_matches_formula():
    w, b = [0.5, -1.0, 2.0], 0.25
    loss = AMPDiscriminatorLoss(linear_disc(w, b), loss_type="lsq", normalize=False, gradient_penalty_coef=2.0,
                                logit_reg_coef=0.1, weight_decay_coef=0.01)
    g = torch.Generator().manual_seed(0)
    e, p = torch.randn(4, 3, generator=g), torch.randn(5, 3, generator=g)
    out = loss(batch(loss, e, p))
    W = torch.tensor(w)
    d_e, d_p = e @ W + b, p @ W + b
    w2 = float((W ** 2).sum())
    expected = ((d_e - 1) ** 2).mean() + ((d_p + 1) ** 2).mean()
    assert out["loss_discriminator"].item() == pytest.approx(float(expected), rel=1e-6)
    # a linear D has gradient w everywhere: penalty = coef * ||w||^2
    assert out["gradient_penalty"].item() == pytest.approx(w2, rel=1e-6)
    assert out["loss_gradient_penalty"].item() == pytest.approx(2.0 * w2, rel=1e-6)
    assert out["loss_logit_reg"].item() == pytest.approx(0.1 * w2, rel=1e-6)
    assert out["loss_weight_decay"].item() == pytest.approx(0.01 * w2, rel=1e-6)
    assert out["score_expert"].item() == pytest.approx(float(d_e.mean()), rel=1e-6)
    assert out["score_policy"].item() == pytest.approx(float(d_p.mean()), rel=1e-6)
    acc = ((d_e > 0).float().mean() + (d_p < 0).float().mean()) / 2
    assert out["accuracy"].item() == pytest.approx(float(acc))
    # all loss_* carry gradients to the discriminator; diagnostics do not
    total = sum(v for k, v in out.items() if k.startswith("loss_"))
    total.backward()
    assert loss.discriminator.weight.grad is not None
    assert not out["score_expert"].requires_grad


def test_gradient_penalty_zero_for_constant_discriminator_positive_otherwise():
    const = AMPDiscriminatorLoss(linear_disc([0.0, 0.0, 0.0], 0.3), normalize=False)
    e, p = torch.randn(8, 3), torch.randn(8, 3)
    out = const(batch(const, e, p))
    assert out["gradient_penalty"].item() == 0.0
    assert out["loss_gradient_penalty"].item() == 0.0
    mlp = AMPDiscriminatorLoss(make_discriminator(3, hidden=(16, 16)))
    assert mlp(batch(mlp, e, p))["loss_gradient_penalty"].item() > 0.0
    with torch.no_grad():  # evaluation: the same values, no graph
        out = mlp.eval()(batch(mlp, e, p))
    assert out["gradient_penalty"].item() > 0.0 and not out["loss_gradient_penalty"].requires_grad
    # the logit layer is not registered twice
    assert sorted(mlp.state_dict()) == sorted([f"discriminator.{k}" for k in mlp.discriminator.state_dict()]
                                              + ["normalizer.mean", "normalizer.var", "normalizer.count"])


@pytest.mark.parametrize("bias, reward", [(1.0, 1.0), (0.0, 0.75), (-1.0, 0.0), (5.0, 0.0), (-20.0, 0.0)])
def test_lsq_style_reward(bias, reward):
    loss = AMPDiscriminatorLoss(linear_disc([0.0, 0.0], bias), normalize=False)
    r = loss.style_reward(torch.zeros(6, 2))
    assert r.shape == (6, 1)
    assert torch.allclose(r, torch.full((6, 1), reward))
    scaled = AMPDiscriminatorLoss(linear_disc([0.0, 0.0], bias), normalize=False, reward_scale=2.0)
    assert torch.allclose(scaled.style_reward(torch.zeros(1, 2)), torch.full((1, 1), 2 * reward))


def test_bce_variant():
    w, b = [1.0, -0.5], 0.1
    loss = AMPDiscriminatorLoss(linear_disc(w, b), loss_type="bce", normalize=False, logit_reg_coef=0.0,
                                weight_decay_coef=0.0)
    e, p = torch.randn(6, 2), torch.randn(7, 2)
    out = loss(batch(loss, e, p))
    W = torch.tensor(w)
    d_e, d_p = e @ W + b, p @ W + b
    expected = (F.binary_cross_entropy_with_logits(d_e, torch.ones(6))
                + F.binary_cross_entropy_with_logits(d_p, torch.zeros(7)))
    assert out["loss_discriminator"].item() == pytest.approx(float(expected), rel=1e-6)
    assert out["loss_logit_reg"].item() == 0.0 and out["loss_weight_decay"].item() == 0.0
    # reward -log(1 - sigmoid(d)) = softplus(d), floored at 1e-4 inside the log
    x = torch.tensor([[0.0, 0.0], [2.0, 0.0], [40.0, 0.0]])
    d = x @ W + b
    r = loss.style_reward(x).squeeze(-1)
    assert r[0].item() == pytest.approx(F.softplus(d[0]).item(), rel=1e-5)
    assert r[1].item() == pytest.approx(F.softplus(d[1]).item(), rel=1e-5)
    assert r[2].item() == pytest.approx(-math.log(1e-4), rel=1e-5)


def test_set_keys_and_errors():
    loss = AMPDiscriminatorLoss(linear_disc([1.0, 1.0], 0.0), normalize=False)
    assert loss.in_keys == [("amp", "expert"), ("amp", "policy")]
    loss.set_keys(expert_observation="demo", policy_observation=("agent", "pairs"), style_reward="r_style")
    td = TensorDict({"demo": torch.ones(3, 2), "agent": {"pairs": -torch.ones(3, 2)}}, batch_size=[])
    out = loss(td)
    assert out["score_expert"].item() == pytest.approx(2.0) and out["score_policy"].item() == pytest.approx(-2.0)
    assert out["accuracy"].item() == 1.0
    assert loss.in_keys == ["demo", ("agent", "pairs")]
    loss.add_style_reward(td, obs_key="demo")
    assert td["r_style"].shape == (3, 1)
    with pytest.raises(ValueError, match="not an accepted tensordict key"):
        loss.set_keys(expert="x")
    with pytest.raises(ValueError, match="features"):
        loss(TensorDict({"demo": torch.ones(3, 5), "agent": {"pairs": torch.ones(3, 5)}}, batch_size=[]))
    with pytest.raises(ValueError, match="loss_type"):
        AMPDiscriminatorLoss(linear_disc([1.0], 0.0), loss_type="wgan")


def test_training_separates_two_gaussians_and_saves_normaliser():
    torch.manual_seed(0)
    dim = 6
    disc = make_discriminator(dim, hidden=(32, 32))
    loss = AMPDiscriminatorLoss(disc)
    opt = torch.optim.Adam(loss.parameters(), lr=1e-3)
    shift = torch.zeros(dim)
    shift[0] = 1.0
    accs = []
    for _ in range(150):
        e = torch.randn(128, dim) * 0.5 + 3 * shift + 10.0
        p = torch.randn(128, dim) * 0.5 - 3 * shift + 10.0
        out = loss(loss.make_batch(e, p))
        opt.zero_grad()
        sum(v for k, v in out.items() if k.startswith("loss_")).backward()
        opt.step()
        accs.append(out["accuracy"].item())
    assert accs[0] < 0.7 and accs[-1] > 0.95  # from chance to separated (seeds 0-3: 0.41-0.52 -> 1.0)
    assert out["score_expert"].item() > 0 > out["score_policy"].item()
    r_e = loss.style_reward(e).mean().item()
    r_p = loss.style_reward(p).mean().item()
    assert r_e > 0.5 > r_p
    # the running statistics (mean ~10 from the offset) are buffers saved with the module
    sd = loss.state_dict()
    assert abs(sd["normalizer.mean"][1].item() - 10.0) < 0.1
    fresh = AMPDiscriminatorLoss(make_discriminator(dim, hidden=(32, 32)))
    fresh.load_state_dict(sd)
    assert torch.allclose(fresh.style_reward(e), loss.style_reward(e))


def test_replay_buffer_and_transition_pairs():
    rb = make_policy_replay_buffer(100, batch_size=16)
    for _ in range(3):
        rb.extend(TensorDict({"policy": torch.randn(60, 8)}, batch_size=[60]))
    assert len(rb) == 100  # a ring: the oldest rows were overwritten
    assert rb.sample()["policy"].shape == (16, 8)
    unstable = torch.zeros(2, 3, 1, dtype=torch.bool)
    unstable[1, 2] = True
    rollout = TensorDict({"amp_obs": torch.arange(12.0).reshape(2, 3, 2),
                          "next": {"amp_obs": 100 + torch.arange(12.0).reshape(2, 3, 2), "unstable": unstable}},
                         batch_size=[2, 3])
    assert transition_pairs(rollout, drop_unstable=False).shape == (6, 4)
    pairs = transition_pairs(rollout)
    assert pairs.shape == (5, 4)
    assert pairs[0].tolist() == [0.0, 1.0, 100.0, 101.0]
    assert pairs[-1].tolist() == [8.0, 9.0, 108.0, 109.0]
    style = torch.ones(6, 1)
    assert torch.allclose(combine_rewards(torch.full((6, 1), 2.0), style, 0.5, 2.0), torch.full((6, 1), 3.0))


def test_judge_scores_reference_motion_above_a_shaken_copy_of_it():
    """A fresh judge trained on the jump clip against two sets of transitions ranks the clip's
    own transitions above the same transitions with joint-velocity noise."""
    from bezlab.evaluation.style import judge_style
    from bezlab.motion.features import AMP_OBS_SLICES
    from bezlab.motion.sampler import TransitionSampler

    clip = TransitionSampler(["jump"], dt=1 / 120, k=2, seed=3).sample(2048)
    shaken = clip.clone()
    for offset in (0, clip.shape[-1] // 2):  # both frames of each (s, s') pair
        vel = AMP_OBS_SLICES["joint_vel"]
        shaken[:, offset + vel.start:offset + vel.stop] += 3.0 * torch.randn(2048, vel.stop - vel.start)
    scores = judge_style(["jump"], {"clip": clip, "shaken": shaken}, dt=1 / 120, steps=150)
    assert scores["clip"] > scores["shaken"] + 0.2, scores


def test_discriminator_from_needs_an_amp_checkpoint(tmp_path):
    from bezlab.envs.factory import compose_config
    from bezlab.objectives.amp import AMPStyle
    from bezlab.training import checkpoint

    checkpoint.save_atomic({"actor": {}}, tmp_path / "checkpoint.pt")
    cfg = compose_config("train", ["algo=amp", f"algo.amp.discriminator_from={tmp_path}"]).algo.amp
    with pytest.raises(ValueError, match="not an AMP run's checkpoint"):
        AMPStyle(cfg, 1 / 120, start=checkpoint.load(tmp_path))
    with pytest.raises(ValueError, match="pass that run's checkpoint"):
        AMPStyle(cfg, 1 / 120)


def test_pose_error_is_zero_on_the_clip_and_grows_with_a_shaken_copy():
    from bezlab.evaluation.style import pose_error
    from bezlab.motion.clip import load_clip

    obs = load_clip("walk").amp_observations()
    pairs = torch.cat([obs[:-1], obs[1:]], -1)
    exact = pose_error(pairs, ["walk"])
    assert exact["joint_rms_rad"] == pytest.approx(0.0, abs=1e-6) and exact["feet_m"] == pytest.approx(0.0, abs=1e-6)
    shaken = pairs.clone()
    shaken[:, 13:31] += 0.2 * torch.randn(len(shaken), 18, generator=torch.Generator().manual_seed(0))
    error = pose_error(shaken, ["walk"])["joint_rms_rad"]
    assert 0.1 < error < 0.2  # the nearest frame absorbs some of the 0.2 rad noise, not all
