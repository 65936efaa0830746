"""bezlab-export and the robot runner: the ONNX policy, run by onnxruntime from raw sensor
readings, gives the joint targets the simulated robot gets from the torch policy."""

import ast
import json
import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

pytest.importorskip("onnx")
pytest.importorskip("onnxruntime")

from bezlab.cli import export_main  # noqa: E402
from bezlab.deploy import export  # noqa: E402
from bezlab.deploy.robot_runner import PolicyRunner  # noqa: E402
from bezlab.envs.factory import compose_config  # noqa: E402
from bezlab.evaluation.policy import load_policy  # noqa: E402
from bezlab.robot import constants as C  # noqa: E402
from bezlab.training import checkpoint  # noqa: E402

RUNNER = Path(__file__).resolve().parents[1] / "bezlab" / "deploy" / "robot_runner.py"
# A tiny run whose policy moves: a unit output gain (not 0.01) and action_scale 1, so that the
# targets reach the joint limits and the comparison is not between near-zero actions.
TINY = ["num_envs=8", "frames=256", "algo.horizon=16", "algo.minibatch=64", "algo.hidden=[16,16]",
        "task.episode_length_s=0.5", "eval.episodes=0", "record.steps=0", "seed=3",
        "algo.init_action_gain=1.0", "task.action_scale=1.0"]


def _train_and_export(tmp, overrides):
    from bezlab.train import train

    train(compose_config("train", overrides), tmp / "run")
    out = tmp / "deploy" / "policy.onnx"
    export_main([f"checkpoint={tmp / 'run'}", f"out={out}"])
    return tmp / "run", out


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    return _train_and_export(tmp_path_factory.mktemp("export"), TINY)


def test_metadata_describes_the_env(exported):
    run, onnx_path = exported
    meta = json.loads(Path(f"{onnx_path}.json").read_text())
    env, _, cfg = load_policy(str(run), 1)
    assert meta["obs_dim"] == env.obs_dim == 65
    assert [t["name"] for t in meta["observation"]] == list(cfg.task.observations)
    assert [t["size"] for t in meta["observation"]] == [18, 18, 3, 3, 2, 3, 18]
    assert meta["observation"][-1]["stop"] == meta["obs_dim"]
    assert meta["joint_names"] == list(C.JOINT_NAMES)
    assert meta["ready_pose"] == pytest.approx(C.ready_pose_vector(), abs=1e-7)
    assert meta["joint_lower"] == pytest.approx([C.JOINT_LIMITS[j][0] for j in C.JOINT_NAMES], abs=1e-6)
    assert meta["frozen_joints"] == ["head_motor_0", "head_motor_1"]
    assert meta["action_scale"] == 1.0 and meta["control_hz"] == 120.0
    # measured on the env at export: BezEnv's last_action is today the action before the last (2)
    assert meta["last_action_lag"] in (1, 2)
    actor = checkpoint.load(run)["actor"]  # the RunningNorm's buffers, updated by training
    stats = {k.rsplit(".", 1)[-1]: v for k, v in actor.items() if k.endswith((".mean", ".var", ".count"))}
    assert stats["count"] > 0 and stats["mean"].abs().max() > 0.01 and (stats["var"] - 1).abs().max() > 0.01
    assert meta["normalization"]["count"] == float(stats["count"])


def _sensors(s, i):
    """Robot i's raw readings in a BezState, as the robot would measure them."""
    heading = s.heading[i]
    c, si = torch.cos(heading), torch.sin(heading)
    tx, ty = s.to_goal[i]
    goal = torch.stack([c * tx + si * ty, -si * tx + c * ty])  # not normalised: the runner does it
    return {"joint_pos": s.joint_pos[i].numpy(), "joint_vel": s.joint_vel[i].numpy(),
            "gyro": s.ang_vel[i].numpy(), "accel": s.accel[i].numpy(), "gravity": s.gravity[i].numpy(),
            "goal_dir": (3.0 * goal).numpy()}


def test_runner_reproduces_the_env_observation_and_targets(exported):
    """Closed loop over episodes with resets: the runner builds each observation from the raw
    sensor values (its own action history included) and its targets match the env's joint
    targets (MuJoCo ctrl) under the deterministic torch policy."""
    closed_loop(*exported)


def test_runner_keeps_the_servo_error_history_as_the_env_does(tmp_path):
    """The same closed loop for a policy that reads servo_error_history: the runner keeps it
    from the joint positions it is given and the targets it sent, across resets."""
    run, onnx_path = _train_and_export(tmp_path, [*TINY, "+task.observations.servo_error_history={steps: 2}"])
    layout = json.loads(Path(f"{onnx_path}.json").read_text())["observation"]
    assert layout[-1]["name"] == "servo_error_history" and layout[-1]["size"] == 36
    assert layout[-1]["params"] == {"steps": 2, "scale": 0.05}
    closed_loop(run, onnx_path)


def test_runner_low_passes_the_actions_as_the_env_does(tmp_path):
    """A policy trained with task.action_filter_hz: the runner filters its actions before the
    targets, as the env does, so the closed loop's targets still match MuJoCo's ctrl."""
    run, onnx_path = _train_and_export(tmp_path, [*TINY, "+task.action_filter_hz=5.0"])
    meta = json.loads(Path(f"{onnx_path}.json").read_text())
    assert meta["action_filter_alpha"] == pytest.approx(1 - math.exp(-2 * math.pi * 5.0 * meta["control_dt"]))
    closed_loop(run, onnx_path, batch=False)  # the graph's batch targets are the unfiltered ones


def closed_loop(run, onnx_path, batch=True):
    from torchrl.envs.utils import ExplorationType, set_exploration_type

    cfg = checkpoint.load(run)["config"]
    quiet = [f"task.observations.{name}.noise=0.0" for name, term in cfg["task"]["observations"].items()
             if "noise" in (term or {})]
    env, actor, _ = load_policy(str(run), 2, [*quiet, "task.episode_length_s=0.1"], seed=1)
    runners = [PolicyRunner(str(onnx_path)) for _ in range(env.num_envs)]
    td, states = env.reset(), [env.state] * env.num_envs
    recorded, resets = [], 0
    with set_exploration_type(ExplorationType.DETERMINISTIC), torch.no_grad():
        for _ in range(40):
            for i, runner in enumerate(runners):
                built = runner.observation(**_sensors(states[i], i))
                np.testing.assert_allclose(built, td["observation"][i].numpy(), rtol=0, atol=1e-5)
            td = actor(td)
            targets = np.stack([r.step(td["observation"][i].numpy()) for i, r in enumerate(runners)])
            out = env.step(td)
            ctrl = env.sim.ctrl.copy()  # the env's joint targets for this action
            np.testing.assert_allclose(targets, ctrl, rtol=0, atol=1e-5)
            recorded.append((td["observation"].clone(), ctrl))
            stepped = env.state
            td = env.step_mdp(out)
            done = td["done"].reshape(-1)
            states = [stepped] * env.num_envs
            if done.any():
                td = env.maybe_reset(td)
                for i in done.nonzero().reshape(-1).tolist():
                    runners[i].reset()
                    states[i] = env.state
                    resets += 1
    assert resets >= 4
    moved = max(float(np.abs(c - np.array(C.ready_pose_vector())).max()) for _, c in recorded)
    assert moved > 0.1  # the policy's targets are far from the ready pose, not near-zero actions
    if not batch:
        return
    # the recorded observations as one batch: ONNX and the plain torch module agree with the env
    obs = torch.cat([o for o, _ in recorded]).numpy()
    ctrl = np.concatenate([c for _, c in recorded])
    np.testing.assert_allclose(runners[0].step(obs), ctrl, rtol=0, atol=1e-5)
    policy, _ = export.policy_from_checkpoint(str(run))
    with torch.no_grad():
        np.testing.assert_allclose(policy(torch.from_numpy(obs))[0].numpy(), ctrl, rtol=0, atol=1e-5)


def test_large_actions_are_clipped_and_frozen_joints_stay(exported):
    """Extreme observations (clipped to ±5 by the RunningNorm) give large actions: the targets
    clip to the joint limits and frozen joints stay at the ready pose, as the actor's actions
    put through the env's rule (written here from the robot constants) say."""
    from tensordict import TensorDict
    from torchrl.envs.utils import ExplorationType, set_exploration_type

    run, onnx_path = exported
    _, actor, _ = load_policy(str(run), 1)
    obs = 50.0 * torch.randn(256, 65, generator=torch.Generator().manual_seed(0))
    with set_exploration_type(ExplorationType.DETERMINISTIC), torch.no_grad():
        action = actor(TensorDict({"observation": obs}, batch_size=[256]))["action"]
    ready = torch.tensor(C.ready_pose_vector())
    lower = torch.tensor([C.JOINT_LIMITS[j][0] for j in C.JOINT_NAMES])
    upper = torch.tensor([C.JOINT_LIMITS[j][1] for j in C.JOINT_NAMES])
    expected = ready + 1.0 * action
    expected[:, :2] = ready[:2]
    expected = torch.minimum(torch.maximum(expected, lower), upper).numpy()
    targets, onnx_action = PolicyRunner(str(onnx_path)).run(obs.numpy())
    np.testing.assert_allclose(onnx_action, action.numpy(), rtol=0, atol=1e-6)
    np.testing.assert_allclose(targets, expected, rtol=0, atol=1e-5)
    assert (targets[:, :2] == ready[:2].numpy()).all()
    assert np.isclose(targets, upper.numpy(), atol=1e-6).any() and np.isclose(targets, lower.numpy(), atol=1e-6).any()


@pytest.mark.parametrize("low, high", [(-1.0, 1.0), (-0.5, 2.0)])
def test_action_is_tanh_normals_deterministic_sample(low, high):
    """Bit for bit, saturated tanh (clamped to 1 - 1e-6) and a non-unit [low, high] included."""
    from torchrl.modules import TanhNormal

    loc = torch.linspace(-20.0, 20.0, 18 * 41).reshape(41, 18)
    dist = TanhNormal(loc, torch.ones_like(loc), low=torch.full((18,), low), high=torch.full((18,), high))
    policy = export.DeployedPolicy(torch.nn.Identity(), torch.nn.Identity(), dist.low, dist.high,
                                   torch.zeros(18), 1.0, [], torch.full((18,), -9.0), torch.full((18,), 9.0))
    target, action = policy(loc)
    expected = dist.deterministic_sample.clamp(-1.0, 1.0)  # BezEnv._step clamps the action
    assert torch.equal(action, expected) and torch.equal(target, expected)
    saturated = 1.0 if high > 1 else 1.0 - torch.finfo(torch.float32).resolution  # SafeTanh's bound
    assert action.abs().max() == torch.tensor(saturated)


def test_runner_needs_neither_torch_nor_bezlab(exported, tmp_path):
    """Copied alone to the robot (with or without the .json: the ONNX file carries a copy),
    robot_runner.py runs without torch and bezlab and parses as Python 3.6."""
    _, onnx_path = exported
    src = RUNNER.read_text()
    ast.parse(src, feature_version=(3, 6))
    assert "__future__" not in src
    shutil.copy(RUNNER, tmp_path / "robot_runner.py")
    shutil.copy(onnx_path, tmp_path / "alone.onnx")  # no alone.onnx.json
    code = ("import sys, runpy; sys.modules['torch'] = None; sys.modules['bezlab'] = None; "
            "sys.argv = ['robot_runner.py', 'alone.onnx']; runpy.run_path('robot_runner.py', run_name='__main__')")
    done = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "walk policy, obs_dim 65, 120 Hz" in done.stdout and "step: median" in done.stdout


def test_runner_refuses_incomplete_readings(exported):
    _, onnx_path = exported
    runner = PolicyRunner(str(onnx_path))
    q = np.array(C.ready_pose_vector())
    reading = dict(joint_pos=q, joint_vel=np.zeros(18), gyro=np.zeros(3), accel=[0, 0, 9.81],
                   gravity=[0, 0, -1], goal_dir=[2.0, 0.0])
    obs = runner.observation(**reading)
    assert obs.dtype == np.float32 and obs.shape == (65,)
    assert (obs[:18] == 0).all() and obs[42:44].tolist() == [1.0, 0.0] and (obs[47:] == 0).all()
    with pytest.raises(ValueError, match="pass gravity="):
        runner.observation(**{**reading, "gravity": None})
    with pytest.raises(ValueError, match="gyro has 2 values"):
        runner.observation(**{**reading, "gyro": [0, 0]})
    with pytest.raises(TypeError, match="unknown observation arguments"):
        runner.observation(**reading, gyroscope=[0, 0, 0])
    with pytest.raises(ValueError, match="non-finite"):
        runner.step(np.full(65, np.nan))
    # last_action follows the env: the action last_action_lag steps back, zero after reset
    for _ in range(runner.lag - 1):
        runner.step(obs)
        assert (runner.observation(**reading)[47:] == 0).all()
    assert runner.step(obs).shape == (18,)
    assert np.abs(runner.observation(**reading)[47:]).max() > 0
    runner.reset()
    assert (runner.observation(**reading)[47:] == 0).all()


def test_export_command_line_errors(tmp_path):
    with pytest.raises(SystemExit, match="checkpoint=<run dir or checkpoint.pt> or policy=<shipped skill> is required"):
        export_main([])
    with pytest.raises(SystemExit, match="unknown option 'output'"):
        export_main(["checkpoint=x", "output=y"])
    with pytest.raises(SystemExit, match="no checkpoint at"):
        export_main([f"checkpoint={tmp_path}"])


def save_with_action_scale_schedule(run, out: Path) -> None:
    """`run`'s checkpoint in `out`, its config given a task.action_scale schedule from 1.0 to 0.5
    over twice the frames it was saved at: 0.75 in its saved curriculum state."""
    ckpt = checkpoint.load(run)
    ckpt["config"]["curriculum"] = {"stages": [], "schedules": [
        {"param": "task.action_scale", "start": 1.0, "end": 0.5, "frames": [0, 2 * ckpt["frames"]]}]}
    checkpoint.save_atomic(ckpt, out / "checkpoint.pt")


def test_export_uses_the_action_scale_of_the_saved_curriculum_state(exported, tmp_path):
    save_with_action_scale_schedule(exported[0], tmp_path)
    onnx_path, json_path = export.export(str(tmp_path))
    assert onnx_path == tmp_path / "policy.onnx"
    assert json.loads(json_path.read_text())["action_scale"] == pytest.approx(0.75)
    runner = PolicyRunner(str(onnx_path))
    obs = np.random.default_rng(0).normal(size=(64, 65)).astype(np.float32)
    targets, action = runner.run(obs)
    expected = np.clip(runner.ready_pose + 0.75 * action, runner.lower, runner.upper)
    expected[:, :2] = runner.ready_pose[:2]
    np.testing.assert_allclose(targets, expected, rtol=0, atol=1e-6)


def test_evaluation_runs_in_the_saved_curriculum_state_unless_overridden(exported, tmp_path):
    # bezlab-eval, -play and -export load a policy the same way: a policy trained under a schedule
    # is measured at the value it was trained with last, not the config's start value
    save_with_action_scale_schedule(exported[0], tmp_path)
    assert load_policy(str(tmp_path), 2)[0].action_scale == pytest.approx(0.75)
    assert load_policy(str(tmp_path), 2, ["task.action_scale=0.3"])[0].action_scale == pytest.approx(0.3)


def test_a_policy_trained_under_a_schedule_of_its_draws_is_evaluated_with_or_without_them(exported, tmp_path):
    # the drawn ranges' schedule is applied at the saved frames where the randomisation stays on,
    # and skipped where the evaluation turns it off (bezlab-eval's default)
    ckpt = checkpoint.load(exported[0])
    ckpt["config"]["randomization"] = {"enabled": True, "contact_time": {"dist": "uniform", "low": 1.0, "high": 3.0}}
    ckpt["config"]["curriculum"] = {"stages": [], "schedules": [
        {"param": "randomization.contact_time.high", "start": 1.0, "end": 3.0, "frames": [0, 2 * ckpt["frames"]]}]}
    checkpoint.save_atomic(ckpt, tmp_path / "checkpoint.pt")
    assert not load_policy(str(tmp_path), 2)[0].randomizer.cfg
    kept = load_policy(str(tmp_path), 2, ["randomization.enabled=true"])[0].randomizer
    assert kept.cfg["contact_time"]["high"] == pytest.approx(2.0)


def test_gravity_from_quaternion_matches_the_env():
    from bezlab.deploy.robot_runner import gravity_from_quaternion
    from bezlab.envs.state import quat_rotate_inverse

    q = torch.nn.functional.normalize(torch.randn(16, 4, generator=torch.Generator().manual_seed(0)), dim=-1)
    expected = quat_rotate_inverse(q, torch.tensor([[0.0, 0.0, -1.0]]).expand(16, 3))
    got = np.stack([gravity_from_quaternion(qi) for qi in q.numpy()])
    np.testing.assert_allclose(got, expected.numpy(), rtol=0, atol=1e-6)
    pitch_forward = [np.cos(0.1), 0.0, np.sin(0.1), 0.0]  # nose down 0.2 rad
    assert gravity_from_quaternion(pitch_forward)[0] > 0  # gravity leans forward in the torso frame
