"""BezEnv against bad input (issue 11): actions, configs, keywords, seeds, files and the docs
that describe the env's conventions."""

import re
from pathlib import Path

import numpy as np
import pytest
import torch
from tensordict.nn import TensorDictModule
from torchrl.data import Composite
from torchrl.envs import SerialEnv
from torchrl.envs.utils import check_env_specs

import bezlab
from bezlab.deploy.export import _last_action_lag
from bezlab.envs import BezEnv, env_config
from bezlab.envs.factory import available
from bezlab.envs.tasks.kick import KickTask
from bezlab.motion.clip import load_clip
from bezlab.motion.retarget import sources as S
from bezlab.cli import retarget_main

ROOT = Path(__file__).resolve().parents[1]


def step(env, action):
    td = env.reset()
    td["action"] = action
    return env.step(td)


# ----------------------------------------------------------------------------- actions (3, 4, 5)
@pytest.mark.parametrize("shape", [(2, 12), (2, 1, 18)])
def test_action_of_wrong_shape_is_an_error_and_the_env_stays_usable(shape):
    env = bezlab.make_env("walk", 2, seed=0)
    with pytest.raises(ValueError, match=re.escape(f"shape [N, 18] = [2, 18], got shape {list(shape)}")):
        step(env, torch.zeros(shape))
    out = step(env, torch.zeros(2, 18))  # a good step and a reset still work
    assert torch.isfinite(out["next", "observation"]).all()
    env.reset()


def test_non_floating_action_is_an_error():
    env = bezlab.make_env("walk", 2, seed=0)
    with pytest.raises(ValueError, match="float32.*got dtype torch.int64"):
        step(env, torch.zeros(2, 18, dtype=torch.int64))
    step(env, torch.zeros(2, 18))


def test_float64_action_is_cast_to_float32_and_copied():
    a, b = bezlab.make_env("walk", 2, seed=0), bezlab.make_env("walk", 2, seed=0)
    action = torch.full((2, 18), 0.1, dtype=torch.float64)
    out64, out32 = step(a, action), step(b, action.float())
    assert a.action.dtype == torch.float32
    assert torch.equal(out64["next", "observation"], out32["next", "observation"])
    action.fill_(0.5)  # the env keeps its own copy, not the caller's tensor
    assert torch.allclose(a.action, torch.full((2, 18), 0.1))


def test_rollout_with_a_grad_requiring_actor_outside_no_grad():
    env = bezlab.make_env("walk", 2, seed=0)
    actor = TensorDictModule(torch.nn.Linear(env.obs_dim, 18), in_keys=["observation"], out_keys=["action"])
    rollout = env.rollout(3, actor)
    assert rollout["action"].requires_grad  # the actor's output, kept as the caller made it
    assert not env.action.requires_grad
    assert torch.isfinite(rollout["next", "observation"]).all()


@pytest.mark.parametrize("bad", [float("nan"), float("inf")])
def test_non_finite_action_row_is_an_unstable_robot(bad, tmp_path, monkeypatch, capfd):
    monkeypatch.chdir(tmp_path)
    env, ref = bezlab.make_env("walk", 2, seed=0), bezlab.make_env("walk", 2, seed=0)
    action = torch.full((2, 18), 0.1)
    step(ref, action.clone())
    action[0, 3] = bad
    out = step(env, action)
    nxt = out["next"]
    assert nxt["unstable"].view(-1).tolist() == [True, False]
    assert nxt["truncated"].view(-1).tolist() == [True, False]
    assert torch.isfinite(nxt["observation"]).all() and torch.isfinite(nxt["reward"]).all()
    assert env.unstable_resets == 1 and env.episode_step.tolist() == [0, 1]
    assert np.isfinite(env.sim.ctrl).all() and np.isfinite(env.sim.qpos).all()  # MuJoCo never saw it
    assert np.array_equal(env.sim.qpos[1], ref.sim.qpos[1])  # the other robot stepped as without it
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists()
    assert "WARNING" not in "".join(capfd.readouterr())


def test_physics_blow_up_writes_no_log_file_in_the_working_directory(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    env = bezlab.make_env("walk", 2, ["robot.servo.legs.damping=-50"], seed=0)
    td = env.reset()
    for _ in range(3):
        td["action"] = torch.zeros(2, 18)
        td = env.step_mdp(env.step(td))
    assert env.unstable_resets > 0  # MuJoCo warned of a bad state: it did blow up
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists()


# ----------------------------------------------------------------------------- specs (6)
def empty_groups(spec, prefix=()):
    """Keys of the empty Composites anywhere in `spec`."""
    found = []
    for key, sub in spec.items():
        if isinstance(sub, Composite):
            found += [prefix + (key,)] if len(sub.keys()) == 0 else empty_groups(sub, prefix + (key,))
    return found


@pytest.mark.parametrize("task", available("task"))
def test_no_empty_group_in_the_specs_or_the_output(task):
    env = bezlab.make_env(task, 2, seed=0)
    assert empty_groups(env.observation_spec) == []
    out = step(env, torch.zeros(2, 18))
    assert set(out["next"].keys()) == set(env.observation_spec.keys()) | {"reward", "done", "terminated",
                                                                          "truncated"}


def test_jump_without_reward_terms_runs_in_a_serial_env():
    env = bezlab.make_env("jump", 2, seed=0)
    assert "reward_terms" not in env.observation_spec.keys()  # jump has no task reward of its own
    check_env_specs(env)
    serial = SerialEnv(2, lambda: bezlab.make_env("jump", 2, seed=0))
    serial.reset()
    rollout = serial.rollout(3)
    assert rollout.shape == (2, 2, 3) and torch.isfinite(rollout["next", "observation"]).all()
    serial.close()


# ----------------------------------------------------------------------------- config values (12)
@pytest.mark.parametrize("override, match", [
    ("task.rewards.upright.weight=big", "task.rewards.upright.weight must be a number, got 'big'"),
    ("task.rewards.fall.height=big", "task.rewards.fall.height must be a number, got 'big'"),
    ("task.terminations.fall.height=low", "task.terminations.fall.height must be a number, got 'low'"),
    ("task.observations.ang_vel.noise=x", "task.observations.ang_vel.noise must be a number"),
    ("task.observations.ang_vel=3", "task.observations.ang_vel must be a mapping"),
    ("task.action_scale=x", "task.action_scale must be a number, got 'x'"),
    ("task.episode_length_s=long", "task.episode_length_s must be a number"),
    ("task.contact_height=x", "task.contact_height must be a number"),
    ("task.reset.joint_noise=x", "task.reset.joint_noise must be a number"),
    ("task.reset.yaw_range=x", "task.reset.yaw_range must be a number"),
    ("sim.substeps=x", "sim.substeps must be an integer, got 'x'"),
    ("sim.substeps=2.5", "sim.substeps must be an integer, got 2.5"),
    ("sim.control_hz=fast", "sim.control_hz must be a number"),
    ("sim.iterations=x", "sim.iterations must be an integer"),
    ("sim.floor_friction=x", "sim.floor_friction must be a number"),
    ("sim.contact_solref=[a,1]", r"sim.contact_solref\[0\] must be a number, got 'a'"),
    ("sim.contact_solref=3", r"sim.contact_solref must be a list"),
])
def test_bad_config_value_names_its_field(override, match):
    with pytest.raises(ValueError, match=match):
        bezlab.make_env("walk", 2, [override])


def test_set_param_weight_names_its_field():
    env = bezlab.make_env("walk", 2, seed=0)
    with pytest.raises(ValueError, match="task.rewards.upright.weight must be a number"):
        env.set_param("task.rewards.upright.weight", "big")


# ----------------------------------------------------------------------------- keywords, device, seeds (13)
def test_task_keyword_names_the_task():
    env = bezlab.make_env(task="kick", num_envs=2)
    assert isinstance(env.task, KickTask) and env.sim.has_ball


def test_task_given_twice_is_an_error():
    with pytest.raises(ValueError, match="task given twice"):
        bezlab.make_env("walk", 2, task="kick")


@pytest.mark.parametrize("group", ["sim", "task", "robot"])
def test_scalar_override_of_a_config_group_is_an_error(group):
    with pytest.raises(ValueError, match=f"{group}=3: {group} is a config group"):
        bezlab.make_env("walk", 2, **{group: 3})


def test_env_on_another_device_than_its_physics_is_an_error():
    with pytest.raises(ValueError, match=r"device='cuda'.*here 'cpu' \(sim.backend=c\)"):
        BezEnv(env_config("walk", 2), 2, device="cuda")
    assert BezEnv(env_config("walk", 2), 2, device="cpu").device == torch.device("cpu")


def test_set_seed_none_draws_a_fresh_seed():
    env = bezlab.make_env("walk", 2, seed=0)
    seeds = []
    for _ in range(2):
        env.set_seed(None)
        seeds.append(env.gen.initial_seed())
    assert seeds[0] != seeds[1] and 0 not in seeds
    # the constructor's seed=None stays seed 0: an env built without a seed is reproducible
    a, b = (BezEnv(env_config("walk", 2), 2) for _ in range(2))
    assert a.gen.initial_seed() == b.gen.initial_seed() == 0
    assert torch.equal(a.reset()["observation"], b.reset()["observation"])


# ----------------------------------------------------------------------------- files and docs (14)
def test_random_bytes_npz_is_not_a_clip(tmp_path):
    path = tmp_path / "noise.npz"
    path.write_bytes(np.random.default_rng(0).bytes(4096))
    with pytest.raises(ValueError, match=f"{re.escape(str(path))}: not a bezlab motion clip") as err:
        load_clip(path)
    assert "allow_pickle" not in str(err.value)


@pytest.mark.parametrize("name", ["noise.bvh", "noise.txt"])
def test_binary_source_to_retarget_is_a_clear_error(tmp_path, name):
    path = tmp_path / name
    path.write_bytes(bytes(range(128, 256)) * 8)
    with pytest.raises(ValueError, match=f"{re.escape(str(path))}: not a text file.*DeepMimic.*BVH"):
        S.read_source(path)
    with pytest.raises(SystemExit) as exit_:
        retarget_main([f"source={path}"])
    err = str(exit_.value.code)  # the one line the command prints to stderr, exit status 1
    assert err.startswith("bezlab-retarget: ") and str(path) in err and "DeepMimic" in err and "BVH" in err


def test_recorder_step_timeline_counts_the_steps_of_the_recording(tmp_path):
    """The "step" timeline keeps counting through an episode's reset (the module docstring)."""
    import rerun as rr

    from bezlab.viz.recorder import record_rollout
    env = bezlab.make_env("walk", 1, ["task.episode_length_s=0.05"], seed=0)  # 6-step episodes
    rec = record_rollout(env, None, tmp_path / "run.rrd", steps=15)
    chunks = rr.chunk.RrdReader(rec["path"]).stream().to_chunks()
    steps = [s for c in chunks if str(c.entity_path).lstrip("/") == "plots/reward/total"
             for s in c.to_record_batch().column("step").to_pylist()]
    assert sorted(steps) == list(range(1, 16))


def test_last_action_lag_is_one_step_as_the_docs_say():
    env = bezlab.make_env("walk", 2, seed=0)
    names = [t.name for t in env.obs_terms]
    start = sum(t(env.state).shape[-1] for t in env.obs_terms[:names.index("last_action")])
    td = env.reset()
    for value in (0.1, -0.3, 2.0):  # 2.0: the observation holds the action as applied, clipped
        td["action"] = torch.full((2, 18), value)
        td = env.step_mdp(env.step(td))
        seen = td["observation"][:, start:start + 18]
        assert torch.allclose(seen, torch.full((2, 18), min(value, 1.0)))  # this step's own action
    assert _last_action_lag(env, start) == 1
    documented = re.search(r"`last_action_lag` \((\d+) today\)", (ROOT / "docs/onboard.md").read_text())
    assert documented and int(documented.group(1)) == 1
