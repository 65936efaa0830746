"""sim.backend=warp: MuJoCo Warp, here on warp's CPU device, agrees with MuJoCo's C engine.

The same model, initial state and actions go through both backends. Agreement is checked for
STEPS control steps (2 physics steps each) within TOL: float32 against float64 is exact to
~1e-6 while no contact starts or ends, and a contact that starts a sub-step apart in the two
engines then grows the gap (~1e-2 rad after 16 steps of random actions). The warp tests are
slow the first time only: warp compiles its kernels (~2-3 min on 2 cores) into its cache.
"""

from __future__ import annotations

import sys

import numpy as np
import pytest
import torch

import bezlab

WARP = ["sim.backend=warp"]
N, STEPS = 4, 8
ACTION_SCALE = 0.3  # random actions in [-0.3, 0.3]: feet lift and land within the 8 steps
TOL = {"joints": 5e-3, "torso_pos": 5e-4, "torso_quat": 2e-3}  # rad, m, quaternion components


@pytest.fixture(scope="module")
def walk_pair():
    pytest.importorskip("mujoco_warp")
    return bezlab.make_env("walk", N, seed=0), bezlab.make_env("walk", N, WARP, seed=0)


def gaps(c_env, w_env, steps: int, scale: float, seed: int = 3) -> dict:
    """Largest gaps between the two backends over `steps` control steps of the same actions."""
    for env in (c_env, w_env):
        env.set_seed(0)
    tc, tw = c_env.reset(), w_env.reset()
    gen = torch.Generator().manual_seed(seed)
    sim = c_env.sim
    r, joints = sim.root_qpos, sim.joint_qpos
    worst = dict.fromkeys((*TOL, "contacts", "reward"), 0.0)
    for _ in range(steps):
        action = scale * (2 * torch.rand(c_env.num_envs, 18, generator=gen) - 1)
        tc["action"], tw["action"] = action, action.clone()
        oc, ow = c_env.step(tc), w_env.step(tw)
        assert not ow["next", "unstable"].any()
        qc, qw = c_env.sim.qpos, w_env.sim.qpos
        for key, cols in (("joints", joints), ("torso_pos", slice(r, r + 3)), ("torso_quat", slice(r + 3, r + 7))):
            worst[key] = max(worst[key], float(np.abs(qc[:, cols] - qw[:, cols]).max()))
        worst["contacts"] = max(worst["contacts"],
                                float((c_env.state.foot_contact != w_env.state.foot_contact).sum()))
        worst["reward"] = max(worst["reward"], float((oc["next", "reward"] - ow["next", "reward"]).abs().max()))
        tc, tw = c_env.step_mdp(oc), w_env.step_mdp(ow)
    return worst


def assert_agree(worst: dict, tol: dict) -> None:
    for key, limit in tol.items():
        assert worst[key] <= limit, f"{key}: the backends differ by {worst[key]:.2e} > {limit:.0e} ({worst})"
    assert worst["contacts"] == 0, f"foot contacts differ: {worst}"


def test_bad_backend_names_the_choices():
    with pytest.raises(ValueError, match=r"sim.backend.*'c'.*'warp'"):
        bezlab.make_env("walk", 2, ["sim.backend=jax"])


def test_missing_mujoco_warp_says_how_to_install(monkeypatch):
    monkeypatch.setitem(sys.modules, "mujoco_warp", None)  # `import mujoco_warp` raises ImportError
    monkeypatch.delitem(sys.modules, "bezlab.envs.sim_warp", raising=False)
    with pytest.raises(ImportError, match=r'pip install -e "\.\[gpu\]"'):
        bezlab.make_env("walk", 2, WARP)


@pytest.mark.slow
def test_walk_matches_c_engine(walk_pair):
    assert type(walk_pair[1].sim).__name__ == "WarpSim" and walk_pair[1].sim.backend == "warp"
    assert_agree(gaps(*walk_pair, STEPS, ACTION_SCALE), TOL)


@pytest.mark.slow
def test_walk_standing_matches_c_engine_closely(walk_pair):
    """Zero actions: no contact starts or ends, so float32 stays within 1e-5 for 24 steps."""
    assert_agree(gaps(*walk_pair, 24, 0.0), dict.fromkeys(TOL, 1e-5))


@pytest.mark.slow
def test_kick_matches_c_engine():
    pytest.importorskip("mujoco_warp")
    pair = bezlab.make_env("kick", N, seed=0), bezlab.make_env("kick", N, WARP, seed=0)
    assert pair[1].sim.has_ball
    worst = gaps(*pair, STEPS, ACTION_SCALE)
    assert_agree(worst, TOL)
    ball = pair[0].sim.ball_qpos
    assert np.abs(pair[0].sim.qpos[:, ball:ball + 3] - pair[1].sim.qpos[:, ball:ball + 3]).max() < 1e-4


@pytest.mark.slow
def test_randomized_fields_reach_warp_worlds():
    """randomization=thesis: each world runs on its own masses, friction, gravity and servos."""
    pytest.importorskip("mujoco_warp")
    over = ["randomization=thesis"]
    c_env, w_env = bezlab.make_env("walk", N, over, seed=0), bezlab.make_env("walk", N, [*over, *WARP], seed=0)
    worst = gaps(c_env, w_env, STEPS, 0.0)  # resets both with seed 0: the same draws
    for field in ("body_mass", "body_ipos", "geom_friction", "opt.gravity", "actuator_gainprm",
                  "actuator_forcerange", "dof_damping", "body_subtreemass"):
        c, w = c_env.sim.batch.expanded(field), w_env.sim.expanded(field)
        assert w is not None and w.shape == c.shape, field
        np.testing.assert_allclose(w, c, rtol=1e-5, atol=1e-6, err_msg=field)
    mass = w_env.sim.expanded("body_mass")
    np.testing.assert_allclose(mass, (w_env.randomizer.nominal["mass"] * w_env.randomizer.values["mass"]).numpy(),
                               rtol=1e-5)
    assert np.ptp(mass[:, 1]) > 0.05  # the worlds differ
    assert_agree(worst, dict.fromkeys(TOL, 1e-5))


@pytest.mark.slow
def test_warp_env_specs(walk_pair):
    from torchrl.envs.utils import check_env_specs

    check_env_specs(walk_pair[1], seed=0)


@pytest.mark.slow
def test_blown_up_world_is_reset_alone(walk_pair):
    env = walk_pair[1]
    td = env.reset()
    env.sim.qvel[1, 0] = np.nan
    td["action"] = torch.zeros(N, 18)
    out = env.step(td)
    assert out["next", "unstable"][:, 0].tolist() == [False, True, False, False]
    assert np.isfinite(env.sim.qpos).all() and torch.isfinite(out["next", "observation"]).all()


@pytest.mark.slow
def test_the_warp_env_stays_on_its_device_without_numpy(monkeypatch):
    """Resets, randomised physics, pushes, reference-state starts and steps read and write warp's
    memory through torch views only: no warp array is turned into numpy, and every tensor the env
    returns is on its device, which is the physics' own (warp's CPU device here)."""
    import warp as wp

    over = [*WARP, "randomization=thesis", "+task.events.push={mode: interval, interval_s: [0.02, 0.05], speed: 0.3}",
            "+task.events.reference_state={mode: reset, clips: [walk], share: 0.5}"]
    env = bezlab.make_env("walk", N, over, seed=0)
    sim = env.sim
    assert env.device == sim.device == torch.device(wp.device_to_torch(sim.wp_device))
    assert sim.tensors.qpos.data_ptr() == sim.dw.qpos.ptr  # a view of warp's memory, not a copy
    assert sim.tensors.qpos.dtype == torch.float32 and sim.expand("body_mass").data_ptr() == sim.mw.body_mass.ptr

    def no_numpy(self, *args, **kwargs):
        raise AssertionError("a warp array was turned into numpy on the env's path")

    monkeypatch.setattr(wp.array, "numpy", no_numpy)
    td = env.reset()
    gen = torch.Generator().manual_seed(0)
    for _ in range(6):
        td["action"] = 0.3 * (2 * torch.rand(N, 18, generator=gen) - 1)
        out = env.step(td)
        td = env.step_mdp(out)
        td["_reset"] = torch.tensor([[True], [False], [False], [False]])
        td = env.reset(td)
    for key, value in out.items(include_nested=True, leaves_only=True):
        assert value.device == env.device, key
    assert env.state.foot_contact.device == env.device and torch.isfinite(out["next", "observation"]).all()
    monkeypatch.undo()
    assert np.ptp(sim.expanded("body_mass")[:, 1]) > 0  # the worlds were drawn their own masses


@pytest.mark.slow
def test_one_world_expands_in_place(walk_pair):
    from bezlab.envs.sim_warp import WarpSim

    sim = WarpSim(walk_pair[1].sim.model, 1, walk_pair[1].sim.substeps)
    assert sim.expanded("body_mass") is None
    sim.expand("body_mass")[0, 1] = 2.0
    sim.set_const(np.arange(1))
    assert sim.expanded("body_mass")[0, 1] == 2.0 and sim.expanded("body_subtreemass") is not None


@pytest.mark.slow
def test_a_warp_rollout_records_like_the_c_engine(walk_pair, tmp_path):
    from bezlab.viz.recorder import read_entities, record_rollout

    c_env, w_env = walk_pair
    runs = [record_rollout(env, None, tmp_path / f"{name}.rrd", steps=10) for name, env in (("c", c_env), ("w", w_env))]
    assert read_entities(runs[1]["path"]) == read_entities(runs[0]["path"])  # the same entities, COM included
    assert "world/bez/com" in read_entities(runs[1]["path"]) and runs[1]["fell"] is False
    # the centre of mass the recorder reads is the engine's, within the backends' agreement
    assert abs(w_env.sim.subtree_com[0, w_env.sim.torso_body] - c_env.sim.subtree_com[0, c_env.sim.torso_body]).max() < 1e-3


def test_a_warp_runs_checkpoint_is_evaluated_on_the_c_engine_unless_told():
    """bezlab-eval/play/export of a checkpoint run on the C engine (the same model; the recorder
    and evaluation read CPU tensors); an explicit override keeps warp."""
    from omegaconf import OmegaConf

    from bezlab.envs.factory import compose_config
    from bezlab.evaluation.policy import checkpoint_config

    ckpt = {"config": OmegaConf.to_container(compose_config("train", WARP), resolve=True)}
    assert ckpt["config"]["sim"]["backend"] == "warp"
    assert checkpoint_config(ckpt, 2).sim.backend == "c"
    assert checkpoint_config(ckpt, 2, WARP).sim.backend == "warp"
