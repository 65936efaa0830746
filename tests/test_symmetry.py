"""The left-right mirror: maps that physics obeys, and a loss with known values that trains."""

from __future__ import annotations

import copy
import math

import pytest
import torch
from tensordict import TensorDict
from tensordict.nn import TensorDictModule

import bezlab
from bezlab.envs.factory import compose_config, env_from_config
from bezlab.nn.models import make_actor_critic
from bezlab.objectives.ppo import PPO
from bezlab.objectives.symmetry import Symmetry, SymmetryLoss
from bezlab.objectives.trainer_hook import ExtensionHook
from bezlab.robot.symmetry import mirror_columns

NOISELESS = ["task.reset.joint_noise=0.0", "task.imu_noise.ang_vel=0.0", "task.imu_noise.accel=0.0"]


def mirror(x, index_sign):
    index, sign = index_sign
    return sign * x[..., index]


@pytest.mark.parametrize("task, extra", [
    ("walk", ["task.observations.projected_gravity.noise=0.0", "+task.observations.foot_contacts={noise: 0.0}"]),
    ("kick", []),
])
def test_mirrored_actions_from_the_ready_pose_give_mirrored_observations(task, extra):
    # robot 1 plays robot 0's random actions mirrored: its observations are robot 0's mirrored,
    # up to the model's own small asymmetry (the torso COM sits 1.7 mm left of centre)
    env = bezlab.make_env(task, 2, NOISELESS + extra, seed=0)
    maps = env.mirror_maps()
    gen = torch.Generator().manual_seed(1)
    td = env.reset()
    err = diff = 0.0
    for _ in range(8):
        a = (torch.rand(18, generator=gen) * 2 - 1) * 0.6
        td["action"] = torch.stack([a, mirror(a, maps["action"])])
        td = env.step(td)["next"]
        obs = td["observation"]
        err = err + (obs[1] - mirror(obs[0], maps["observation"])).abs()
        diff = diff + (obs[1] - obs[0]).abs()
    start = 0
    for term, k in zip(env.obs_terms, env.obs_sizes):  # every term, each against its own scale
        cols = slice(start, start + k)
        start += k
        if float(diff[cols].sum()) > 1e-3:  # a term the two robots differ in (not one both read alike)
            assert float(err[cols].sum()) < 0.1 * float(diff[cols].sum()), term.name


def test_mirroring_twice_is_the_identity_and_a_term_without_a_rule_is_named():
    env = bezlab.make_env("kick", 1, ["+task.critic_observations.lin_vel={}"])
    x = torch.randn(5, env.obs_dim)
    for key in ("observation", "action"):
        maps = env.mirror_maps()[key]
        y = torch.randn(5, len(maps[0]))
        assert torch.equal(mirror(mirror(y, maps), maps), y)
    assert not torch.equal(mirror(x, env.mirror_maps()["observation"]), x)
    with pytest.raises(ValueError, match="physics.*no mirror rule.*MIRROR_RULES"):
        bezlab.make_env("walk", 1, ["+task.observations.physics={}", "randomization=ground"]).mirror_maps()
    with pytest.raises(ValueError, match=r"'joints' is for 18 values \(or a history of them\), got a block of 3"):
        mirror_columns([("joints", 3)])


def test_a_history_of_joint_values_mirrors_each_entry_as_one_joint_vector():
    one_index, one_sign = mirror_columns([("joints", 18)])
    index, sign = mirror_columns([("vector", 3), ("joints", 36)])
    assert index == [0, 1, 2] + [3 + i for i in one_index] + [21 + i for i in one_index]
    assert sign == [1.0, -1.0, 1.0] + one_sign + one_sign
    env = bezlab.make_env("walk", 1, ["+task.observations.servo_error_history={steps: 2}"])
    index, sign = env.mirror_maps()["observation"]
    x = torch.randn(4, env.obs_dim)
    assert torch.equal(mirror(mirror(x, (index, sign)), (index, sign)), x)
    assert len(index) == env.obs_dim == 65 + 36


def linear_policy(weight: torch.Tensor) -> TensorDictModule:
    layer = torch.nn.Linear(weight.shape[1], weight.shape[0], bias=False)
    with torch.no_grad():
        layer.weight.copy_(weight)
    return TensorDictModule(layer, in_keys=["observation"], out_keys=["loc"])


def test_the_symmetry_loss_has_its_hand_computed_value():
    # observation (a, b) mirrors to (b, a), action (u, v) to (v, u)
    obs_map = (torch.tensor([1, 0]), torch.tensor([1.0, 1.0]))
    act_map = (torch.tensor([1, 0]), torch.tensor([1.0, 1.0]))
    td = TensorDict({"observation": torch.tensor([[1.0, 2.0]])}, [1])
    # loc = (a, b) is symmetric: loc(b, a) = (b, a) = swap(loc(a, b)), and so is its tanh
    assert float(SymmetryLoss(linear_policy(torch.eye(2)), obs_map, act_map, 0.5)(td)["loss_symmetry"].detach()) == 0.0
    # loc = (a, 0): the mirrored state (2, 1) acts tanh(2, 0); the mirrored action is
    # swap(tanh(1, 0)) = (0, tanh 1); gap (tanh 2, -tanh 1), mean square, times coef 0.5
    lopsided = linear_policy(torch.tensor([[1.0, 0.0], [0.0, 0.0]]))
    expected = 0.5 * (math.tanh(2.0) ** 2 + math.tanh(1.0) ** 2) / 2
    assert float(SymmetryLoss(lopsided, obs_map, act_map, 0.5)(td)["loss_symmetry"].detach()) == pytest.approx(expected)
    gap = SymmetryLoss(lopsided, obs_map, act_map, 0.5).gap(td["observation"]).detach()
    torch.testing.assert_close(gap, torch.tensor([[math.tanh(2.0), -math.tanh(1.0)]]))
    # a frozen joint's action is left out: only the first action's gap counts
    masked = SymmetryLoss(lopsided, obs_map, act_map, 0.5, action_mask=torch.tensor([True, False]))
    assert float(masked(td)["loss_symmetry"].detach()) == pytest.approx(0.5 * math.tanh(2.0) ** 2)
    with pytest.raises(ValueError, match="not a permutation"):
        SymmetryLoss(lopsided, (torch.tensor([0, 0]), torch.ones(2)), act_map)
    with pytest.raises(ValueError, match="symmetry_coef must be > 0"):
        SymmetryLoss(lopsided, obs_map, act_map, 0.0)
    with pytest.raises(ValueError, match="PPO"):
        ExtensionHook(Symmetry(SymmetryLoss(lopsided, obs_map, act_map)))


def test_ppo_with_the_symmetry_loss_makes_the_policy_more_symmetric_than_ppo_alone():
    cfg = compose_config("train", ["num_envs=8", "algo.horizon=8", "algo.minibatch=64", "algo.hidden=[32,32]",
                                   "algo.init_action_gain=1.0", "algo.epochs=16", "algo.kl_target=null", "algo.lr=3e-3"])
    env = env_from_config(cfg, seed=0)
    torch.manual_seed(0)
    nets = make_actor_critic(env.obs_dim, env.action_spec, cfg.algo)
    with torch.no_grad():
        batch = env.rollout(8, nets[0], break_when_any_done=False)
    maps = env.mirror_maps()
    after = {}
    for coef in (0.0, 10.0):  # the same start and batch, with and without the loss
        actor, critic, norm = copy.deepcopy(nets)
        sym = SymmetryLoss(actor.module[0], maps["observation"], maps["action"], coef=10.0)
        metrics = PPO(actor, critic, norm, cfg.algo, extensions=[Symmetry(sym)] if coef else []).update(batch.clone())
        with torch.no_grad():
            after[coef] = float(sym(batch.reshape(-1))["loss_symmetry"])
    assert metrics["loss/symmetry"] > 0.0
    assert after[10.0] < 0.5 * after[0.0], after


def test_bezlab_train_with_a_symmetry_coef_logs_a_shrinking_gap(tmp_path):
    from bezlab.train import train
    cfg = compose_config("train", ["num_envs=8", "algo.horizon=8", "algo.minibatch=64", "algo.hidden=[32,32]",
                                   "algo.init_action_gain=1.0", "algo.symmetry_coef=10.0", "frames=640", "algo.epochs=16",
                                   "algo.kl_target=null", "algo.lr=3e-3",
                                   "eval.episodes=0", "record.steps=0"])
    train(cfg, tmp_path / "run")
    rows = (tmp_path / "run" / "train" / "scalars" / "loss" / "symmetry.csv").read_text().split()
    gaps = [float(r.split(",")[1]) for r in rows]
    assert len(gaps) == 10 and gaps[-1] < 0.5 * gaps[0], gaps
