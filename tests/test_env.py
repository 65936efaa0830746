"""BezEnv: specs, seeding, partial resets, unstable physics, observation choice."""

import numpy as np
import pytest
import torch
from torchrl.envs.utils import check_env_specs

import bezlab
from helpers import zero_step


def test_check_env_specs_walk(walk_env):
    check_env_specs(walk_env)


def test_reward_terms_are_in_the_output_and_sum_to_the_reward():
    env = bezlab.make_env("walk_thesis", 3, seed=0,
                          task={"rewards": {"upright": {"weight": 0.5}, "alive": {"weight": 0.1}}})
    out, _ = zero_step(env, env.reset(), 5)
    terms = out["next", "reward_terms"]
    assert set(terms.keys()) == {"velocity_forward", "upright", "alive"}  # zero weights are off
    total = sum(terms[k] for k in terms.keys())
    assert torch.allclose(total, out["next", "reward"], atol=1e-6)
    assert torch.allclose(terms["alive"], torch.full((3, 1), 0.1))
    assert torch.allclose(terms["upright"], torch.full((3, 1), 0.5), atol=0.01)  # standing upright


def rollout_positions(seed, steps=60, nan_robot=None, n=4):
    env = bezlab.make_env("walk", n, seed=seed)
    gen = torch.Generator().manual_seed(123)
    td = env.reset()
    obs, qpos = [], []
    for i in range(steps):
        if nan_robot is not None and i == 20:
            env.sim.qvel[nan_robot, 8] = np.nan
        td["action"] = torch.rand(n, 18, generator=gen) * 0.4 - 0.2
        out = env.step(td)
        obs.append(out["next", "observation"].clone())
        qpos.append(env.sim.qpos.copy())
        td = env.step_mdp(out)
    return torch.stack(obs), np.stack(qpos), env, out


def test_same_seed_same_rollout_different_seed_differs():
    a, qa, _, _ = rollout_positions(1)
    b, qb, _, _ = rollout_positions(1)
    c, _, _, _ = rollout_positions(2)
    assert torch.equal(a, b) and np.array_equal(qa, qb)
    assert not torch.equal(a, c)


def test_forced_nan_resets_only_that_robot():
    _, ref, _, _ = rollout_positions(1, steps=21)
    obs, q, env, _ = rollout_positions(1, steps=21, nan_robot=2)
    others = [0, 1, 3]
    assert np.array_equal(q[:, others], ref[:, others])  # the other robots' physics is untouched
    assert torch.isfinite(obs).all() and np.isfinite(q).all()
    assert env.unstable_resets == 1
    assert q[-1, 2, 2] == pytest.approx(env.sim.ready_qpos[2], abs=0.01)  # back in the ready pose
    assert env.state.episode_step[2] == 0 and env.state.episode_step[0] == 21


def test_unstable_robot_is_flagged_done_and_truncated():
    env = bezlab.make_env("walk", 3, seed=0)
    td = env.reset()
    env.sim.qvel[1, 6] = np.inf
    out, _ = zero_step(env, td)
    nxt = out["next"]
    assert nxt["unstable"].view(-1).tolist() == [False, True, False]
    assert nxt["truncated"].view(-1).tolist() == [False, True, False]
    assert not nxt["terminated"].any()


def test_each_blow_up_is_caught_once():
    """A robot whose physics blew up is flagged on that step only (its reset clears MuJoCo's
    warnings), and a later blow-up of another robot is caught."""
    env = bezlab.make_env("walk", 3, seed=0)
    td = env.reset()
    env.sim.qpos[0, 2] = np.nan  # MuJoCo warns (bad qpos) and resets that data itself
    flagged = []
    for step in range(4):
        if step == 2:
            env.sim.qvel[2, 7] = np.nan
        out, td = zero_step(env, td)
        flagged.append(out["next", "unstable"].view(-1).tolist())
    assert flagged == [[True, False, False], [False] * 3, [False, False, True], [False] * 3]
    assert env.unstable_resets == 2


def test_partial_reset_resets_only_masked_robots():
    env = bezlab.make_env("walk", 3, seed=0)
    gen = torch.Generator().manual_seed(0)
    td = env.reset()
    for _ in range(30):
        td["action"] = torch.rand(3, 18, generator=gen) - 0.5
        td = env.step_mdp(env.step(td))
    before = env.sim.qpos.copy()
    td["_reset"] = torch.tensor([[False], [True], [False]])
    env.reset(td)
    after = env.sim.qpos
    assert np.array_equal(before[[0, 2]], after[[0, 2]])
    assert not np.array_equal(before[1], after[1])
    assert env.episode_step.tolist() == [30, 0, 30]


def test_time_limit_truncates():
    env = bezlab.make_env("walk", 2, seed=0, task={"episode_length_s": 0.1})
    td = env.reset()
    for i in range(12):
        out, td = zero_step(env, td)
    assert out["next", "truncated"].all() and not out["next", "terminated"].any()


def test_observation_terms_chosen_by_config():
    base = bezlab.make_env("walk_thesis", 2, seed=0)
    assert base.obs_dim == 18 + 18 + 3 + 3 + 2  # the thesis table, feet off
    assert bezlab.make_env("walk", 2, seed=0).obs_dim == base.obs_dim + 3 + 18  # + gravity, last action
    feet = bezlab.make_env("walk_thesis", 2, seed=0,
                           task={"observations": {"foot_contacts": {"noise": 0.0}}})
    assert feet.obs_dim == base.obs_dim + 8
    less = bezlab.make_env("walk_thesis", 2, ["~task.observations.joint_vel"], seed=0)
    assert less.obs_dim == base.obs_dim - 18
    out, _ = zero_step(feet, feet.reset(), 60)
    assert torch.equal(out["next", "observation"][:, -8:], torch.ones(2, 8))  # settled: all corners touch


def test_random_goal_lies_in_box_around_start():
    env = bezlab.make_env("walk", 64, ["task.params.goal_mode=random"], seed=0)
    env.reset()
    offset = env.goal_xy - env.start_xy
    assert (offset.abs() <= 1.0 + 1e-6).all() and (offset.norm(dim=-1) >= 0.3 - 1e-6).all()
    assert offset[:, 1].std() > 0.3  # goals spread sideways, not only straight ahead
    fixed = bezlab.make_env("walk", 4, seed=0)
    fixed.reset()
    assert torch.allclose(fixed.goal_xy - fixed.start_xy, torch.tensor([[2.0, 0.0]]).expand(4, 2))


def test_action_is_ready_pose_plus_scaled_action_clipped_to_limits():
    env = bezlab.make_env("walk", 2, seed=0, task={"action_scale": 3.0})
    td = env.reset()
    td["action"] = torch.tensor([[0.1] * 18, [1.0] * 18])
    env.step(td)
    ctrl = torch.from_numpy(env.sim.ctrl).float()
    expected = torch.minimum(torch.maximum(env.ready_pose + 3.0 * td["action"], env.lower), env.upper)
    expected[:, :2] = env.ready_pose[:2]  # head joints are frozen in the walk config
    assert torch.allclose(ctrl, expected, atol=1e-6)
    knee = bezlab.robot.constants.joint_index("left_leg_motor_3")
    assert ctrl[1, knee] == 0.0  # -1.176 + 3 is past the knee's upper limit 0
    assert ctrl[0, knee] == pytest.approx(-1.176 + 0.3)


def test_a_state_read_after_the_batch_stepped_refuses_its_derived_fields(walk_env):
    td = walk_env.reset()
    old = walk_env.state
    assert old.foot_contact.shape == (walk_env.num_envs, 8)  # read in its own step: fine
    zero_step(walk_env, td)
    assert old.joint_pos.shape[-1] == 18  # qpos/qvel fields are copies, always valid
    with pytest.raises(RuntimeError, match="joint_torque: this state is older than the batch"):
        old.joint_torque
    from bezlab.envs.state import BezState
    with pytest.raises(AttributeError, match="pass foot_contact=... when building it by hand"):
        BezState(torso_pos=old.torso_pos).foot_contact


def test_the_c_engine_gives_the_env_torch_views_of_its_batch():
    """sim.tensors are the batch's own memory; expand's views reach the per-robot model; push,
    reset and step speak torch (the interface the warp backend shares)."""
    env = bezlab.make_env("walk", 3, seed=0)
    sim = env.sim
    assert env.device == sim.device == torch.device("cpu") and sim.tensors.qpos.dtype == torch.float64
    assert sim.tensors.qpos.data_ptr() == sim.batch.qpos.ctypes.data
    sim.expand("body_mass")[1, sim.torso_body] = 2.5
    assert sim.batch.expanded("body_mass")[1, sim.torso_body] == 2.5
    v0 = sim.qvel[:, sim.root_dof:sim.root_dof + 2].copy()
    sim.push(torch.tensor([2]), torch.tensor([[0.3, -0.2]]))
    np.testing.assert_allclose(sim.qvel[:, sim.root_dof:sim.root_dof + 2] - v0, [[0, 0], [0, 0], [0.3, -0.2]])
    qpos, qvel = sim.standing_start(1)
    sim.reset(torch.tensor([0]), qpos, qvel)
    assert np.abs(sim.qvel[0]).max() == 0 and sim.site_xpos[0, sim.corner_sites, 2].min() == pytest.approx(1e-4)
    failed = sim.step()
    assert failed.dtype == torch.long and len(failed) == 0
