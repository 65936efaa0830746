"""Bad inputs against the entry points (bezlab-train and its resume, bezlab-eval, bezlab-play,
bezlab-export, bezlab-report, bezlab-retarget, checkpoint loading, make_env): each gives a clear
error that names what is wrong, before anything runs, and writes nothing outside the run directory.
The env's own bad inputs (actions of the wrong shape, dtype or value) are in
tests/test_env_hardening.py."""

from __future__ import annotations

import os
import re
import stat
from pathlib import Path

import pytest
import torch

from bezlab.cli import eval_main, export_main, play_main, retarget_main
from bezlab.envs.factory import compose_config
from bezlab.report import main as report_main
from bezlab.report import read_run
from bezlab.train import train
from bezlab.training import checkpoint
from bezlab.training.run_dir import RunLock, merge_overrides
from helpers import bezlab_train

CHEAP = ["num_envs=8", "algo.horizon=8", "algo.minibatch=64", "algo.hidden=[16,16]",
         "task.episode_length_s=0.5", "eval.episodes=0", "record.steps=0"]
PER_BATCH = 64


def cheap_cfg(*overrides: str):
    return compose_config("train", [*CHEAP, *overrides])


def files_under(folder: Path) -> set[str]:
    return {str(p.relative_to(folder)) for p in folder.rglob("*")}


@pytest.fixture(scope="module")
def trained(tmp_path_factory) -> Path:
    """A finished tiny walk run (in-process), read by the eval/play/report cases."""
    run = tmp_path_factory.mktemp("trained") / "run"
    train(cheap_cfg("frames=256"), run)
    return run


# ---------------------------------------------------------------- 1. no code runs from a file
class Payload:
    """Unpickling this runs `touch <marker>`: what a crafted checkpoint would do."""

    def __init__(self, marker: Path):
        self.marker = marker

    def __reduce__(self):
        return (os.system, (f"touch {self.marker}",))


def crafted_checkpoint(folder: Path) -> tuple[Path, Path]:
    marker = folder / "PWNED"
    path = folder / "evil" / "checkpoint.pt"
    path.parent.mkdir(parents=True)
    torch.save({"actor": Payload(marker), "frames": 1, "final": True, "config": {}}, path)
    return path, marker


def test_a_crafted_checkpoint_is_refused_unread_by_load_eval_and_report(tmp_path):
    path, marker = crafted_checkpoint(tmp_path)
    with pytest.raises(ValueError, match="not a safe bezlab checkpoint"):
        checkpoint.load(path)
    with pytest.raises(SystemExit, match="not a safe bezlab checkpoint"):
        eval_main([f"checkpoint={path}", "episodes=1"])
    row = read_run(path.parent)  # bezlab-report only scans, and must not run it either
    assert row["status"].startswith("failed: unreadable checkpoint")
    assert not marker.exists()


def test_real_checkpoints_load_safely_and_are_ordinary_files(trained):
    ckpt = checkpoint.load(trained)  # weights_only=True
    assert ckpt["final"] is True and isinstance(ckpt["config"], dict)
    mode = stat.S_IMODE((trained / "checkpoint.pt").stat().st_mode)
    assert mode == 0o666 & ~_umask()  # not mkstemp's 0600


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def test_a_non_checkpoint_file_is_a_clear_error(tmp_path):
    junk = tmp_path / "checkpoint.pt"
    junk.write_bytes(os.urandom(300))
    with pytest.raises(ValueError, match="not a readable torch checkpoint"):
        checkpoint.load(junk)


# ---------------------------------------------------------------- 2. names that become files
def test_a_stage_name_that_escapes_the_run_dir_is_refused_before_training(tmp_path):
    run = tmp_path / "a" / "b" / "run"
    cfg = cheap_cfg("frames=128", "+curriculum.stages=[{name: /../../../x/ESC}]")
    with pytest.raises(ValueError, match=r"curriculum.stages\[0\].name must be"):
        train(cfg, run)
    assert not list(tmp_path.rglob("*.pt")) and not list(tmp_path.rglob("ESC*"))


# ---------------------------------------------------------------- 7. resume recomposes the config
def test_merge_overrides_replaces_keys_and_keeps_additions_and_deletions():
    saved = ["task=kick", "frames=100", "+task.rewards.x.weight=1", "~task.observations.last_action"]
    new = ["frames=200", "task.rewards.x.weight=2", "algo=ppo_isaac"]
    assert merge_overrides(saved, new) == ["task=kick", "~task.observations.last_action", "frames=200",
                                           "+task.rewards.x.weight=2", "algo=ppo_isaac"]
    assert merge_overrides(["+a.b=1"], ["~a.b"]) == []  # the added key is simply not added


@pytest.mark.slow
def test_resume_with_a_group_override_and_a_deleted_key_recomposes_the_run(tmp_path):
    run = tmp_path / "run"
    first = bezlab_train([*CHEAP, "task=kick", "frames=128", "~task.observations.imu_accel",
                          f"hydra.run.dir={run}"], tmp_path)
    assert first.returncode == 0, first.stderr[-3000:]
    resumed = bezlab_train([f"resume={run}", "frames=256", "algo=ppo_isaac", "algo.hidden=[16,16]",
                            "algo.minibatch=64"], tmp_path)
    assert resumed.returncode == 0, resumed.stderr[-3000:]
    ckpt = checkpoint.load(run)
    assert ckpt["frames"] == 256 and ckpt["final"] is True
    cfg = ckpt["config"]
    assert cfg["task"]["name"] == "kick" and cfg["algo"]["reward_scale"] == 0.01  # ppo_isaac's
    assert "imu_accel" not in cfg["task"]["observations"]  # the deletion still holds
    # the resume wrote into the run (its own .hydra/resume_*), not into a new empty outputs/ dir
    assert not (tmp_path / "outputs").exists()
    assert len(list((run / ".hydra").glob("resume_*"))) == 1


# ---------------------------------------------------------------- 8. a resume never loses data
def test_resume_from_an_older_file_is_refused_unless_forced(tmp_path):
    run = tmp_path / "run"
    train(cheap_cfg("frames=256", "checkpoint_every=1"), run)
    early = checkpoint.load(run)
    early["frames"], early["iteration"] = 128, 2
    checkpoint.save_atomic(early, run / "early_backup.pt")
    before = {p: p.read_bytes() for p in run.rglob("*") if p.is_file() and p.name != ".lock"}

    with pytest.raises(ValueError, match="resume_force=true"):
        train(cheap_cfg("frames=512", f"resume={run / 'early_backup.pt'}"), run)
    after = {p: p.read_bytes() for p in run.rglob("*") if p.is_file() and p.name != ".lock"}
    assert after == before  # no CSV cut, no checkpoint replaced

    train(cheap_cfg("frames=256", f"resume={run / 'early_backup.pt'}", "resume_force=true"), run)
    assert checkpoint.load(run)["frames"] == 256


# ---------------------------------------------------------------- 9. one writer; no litter
@pytest.mark.slow
def test_a_resume_while_the_run_is_held_is_refused_and_stale_temporaries_go(tmp_path):
    run = tmp_path / "run"
    train(cheap_cfg("frames=128"), run)
    stale = run / ".checkpoint.pt.abc123.tmp"  # what a kill -9 mid-write leaves
    stale.write_bytes(b"x" * 1000)
    with RunLock(run) as held:
        assert not stale.exists()  # cleared by the holder of the lock
        stale.write_bytes(b"x")
        proc = bezlab_train([f"resume={run}", "frames=256"], tmp_path)
        assert proc.returncode != 0
        assert f"in use by another bezlab-train (pid {os.getpid()})" in proc.stderr
        assert stale.exists()  # a refused resume touches nothing
        assert held
    assert checkpoint.load(run)["frames"] == 128


@pytest.mark.slow
def test_a_second_run_into_a_busy_run_dir_is_refused_at_once(tmp_path):
    """Two runs started in the same second share Hydra's timestamped folder: the second must say so,
    not wait silently for the first (waiting is for a sweep's jobs, which may train each other's parents)."""
    run = tmp_path / "run"
    with RunLock(run):
        proc = bezlab_train([*CHEAP, "frames=128", f"hydra.run.dir={run}"], tmp_path, timeout=60)
    assert proc.returncode != 0 and f"in use by another bezlab-train (pid {os.getpid()})" in proc.stderr


@pytest.mark.slow
def test_train_log_says_what_the_run_did(tmp_path):
    run = tmp_path / "run"
    proc = bezlab_train([*CHEAP, "frames=128", f"hydra.run.dir={run}"], tmp_path)
    assert proc.returncode == 0, proc.stderr[-3000:]
    text = (run / "train.log").read_text()
    assert "iteration 2: 128 frames" in text and "finished: 128 frames" in text


# ---------------------------------------------------------------- 10. unstable physics is seen
def test_unstable_physics_stops_training_with_a_reason_and_is_never_scored(tmp_path, trained):
    run = tmp_path / "run"
    with pytest.raises(RuntimeError, match="unstable"):
        train(cheap_cfg("frames=4096", "robot.servo.legs.damping=-50"), run)
    rates = (run / "train" / "scalars" / "unstable" / "rate.csv").read_text().split()
    assert len(rates) >= 3 and all(float(r.split(",")[1]) > 0.5 for r in rates)
    assert not (run / "checkpoint.pt").exists()  # nothing worth keeping was learned

    from bezlab.cli import run_eval

    _, results = run_eval(str(trained), 3, ["robot.servo.legs.damping=-50"])
    assert results["unstable_of_3"] == 3 and results["unstable_random_of_3"] == 3
    assert results["velocity_straight_m_s"] is None and results["velocity_random_m_s"] is None
    assert results["fell_of_3"] == 0  # an unstable attempt is not a result of any kind


# ---------------------------------------------------------------- 11. NaN losses stop training
def test_a_non_finite_loss_stops_training_and_keeps_the_last_good_checkpoint(tmp_path):
    run = tmp_path / "run"
    train(cheap_cfg("frames=128"), run)
    good = (run / "checkpoint.pt").read_bytes()
    # 1e39 overflows float32: every reward is inf, so GAE and the loss are not finite
    with pytest.raises(FloatingPointError, match=r"non-finite loss \(nan\) at iteration 3"):
        train(cheap_cfg("frames=512", f"resume={run}", "task.rewards.alive.weight=1e39"), run)
    assert (run / "checkpoint.pt").read_bytes() == good
    assert all(torch.isfinite(v).all() for v in checkpoint.load(run)["actor"].values() if v.is_floating_point())


# ---------------------------------------------------------------- 12. one schema, every entry point
@pytest.mark.parametrize("override, message", [
    ("algo.lr=fast", "algo.lr"),
    ("algo.horizon=0", "algo.horizon must be an integer >= 1"),
    ("checkpoint_every=0", "checkpoint_every must be an integer >= 1"),
    ("algo.gamma=1.5", r"algo.gamma must be in \[0, 1\]"),
    ("algo.init_from_std=-1", "algo.init_from_std must be positive, or null"),
    ("algo.init_from_optim=maybe", "algo.init_from_optim"),
    ("algo.init_from_optim=true", "algo.init_from_optim=true needs init_from"),
    ("algo.symmetry_coef=-1", "algo.symmetry_coef must be >= 0"),
    ("algo.loc_bound=0", "algo.loc_bound must be positive, or null"),
    ("algo.loc_bound_fallback=-5", "algo.loc_bound_fallback must be positive, or null"),
    ("algo.reward_scale=nan", "algo.reward_scale must be a finite number"),
    ("collector.kind=fast", r"collector.kind must be one of \['sync', 'multisync'\]"),
    ("sim.solver=magic", "sim.solver must be one of"),
    ("task.rewards.upright.weight=big", "task.rewards.upright.weight"),
])
def test_bad_train_values_are_refused_before_anything_runs(tmp_path, override, message):
    run = tmp_path / "run"
    with pytest.raises(ValueError, match=message):
        train(cheap_cfg("frames=128", override), run)
    assert not (run / "checkpoint.pt").exists() and not (run / "train").exists()


def test_adam_moments_from_a_shipped_policy_are_refused_before_anything_runs(tmp_path):
    with pytest.raises(ValueError, match="a shipped policy keeps no optimiser state"):
        train(cheap_cfg("frames=128", "init_from=policy:walk", "algo.init_from_optim=true"), tmp_path / "run")
    assert not (tmp_path / "run" / "train").exists()


def test_a_symmetry_loss_on_a_recurrent_policy_is_refused_before_anything_runs(tmp_path):
    with pytest.raises(ValueError, match="algo.symmetry_coef needs a feed-forward policy"):
        train(cheap_cfg("frames=128", "algo.symmetry_coef=1.0", "algo.lstm_hidden=8"), tmp_path / "run")
    assert not (tmp_path / "run").exists()


@pytest.mark.slow
def test_the_train_command_refuses_a_bad_value_naming_it(tmp_path):
    proc = bezlab_train([*CHEAP, "frames=128", "algo.horizon=0", f"hydra.run.dir={tmp_path / 'run'}"], tmp_path)
    assert proc.returncode != 0 and "algo.horizon must be an integer >= 1" in proc.stderr


KEY_VALUE_MAINS = [(eval_main, "bezlab-eval", ["checkpoint", "episodes", "physics"]),
                   (play_main, "bezlab-play", ["checkpoint", "steps", "robot"]),
                   (export_main, "bezlab-export", ["checkpoint", "out", "opset"]),
                   (report_main, "bezlab-report", ["path", "out", "name", "against"]),
                   (retarget_main, "bezlab-retarget", ["source", "format", "out", "force", "list"])]


@pytest.mark.parametrize("main, command, keys", KEY_VALUE_MAINS)
@pytest.mark.parametrize("flag", ["--help", "-h"])
def test_every_key_value_entry_point_prints_its_keys_on_help(capsys, main, command, keys, flag):
    with pytest.raises(SystemExit) as exit_:
        main(["out=x", flag])
    assert exit_.value.code == 0
    text = capsys.readouterr().out
    assert text.startswith(f"usage: {command} key=value ...")
    for key in keys:
        assert re.search(rf"^  {key}\b", text, re.M), key


@pytest.mark.parametrize("main, command, keys", KEY_VALUE_MAINS)
def test_every_key_value_entry_point_refuses_a_flag_naming_its_keys(main, command, keys):
    with pytest.raises(SystemExit, match=f"^{command}: arguments are key=value, got '--out'; options: {keys[0]}, "):
        main(["--out", "x"])
    with pytest.raises(SystemExit, match=f"^{command}: unknown option 'nokey'; options: {keys[0]}"):
        main(["nokey=1"])


@pytest.mark.parametrize("main, args, message", [
    (eval_main, ["sim.substepz=4"], "unknown config key 'sim.substepz'"),
    (eval_main, ["algo.lr=fast"], "algo.lr"),
    (eval_main, ["task.episode_lenght_s=3"], "unknown config key 'task.episode_lenght_s'"),
    (eval_main, ["episodes=0"], "episodes must be positive"),
    (play_main, ["sim.substepz=4"], "unknown config key 'sim.substepz'"),
    (play_main, ["sim.substeps=0"], "sim.substeps must be an integer >= 1"),
])
def test_eval_and_play_overrides_are_checked(tmp_path, trained, main, args, message):
    before = files_under(trained)
    with pytest.raises(SystemExit, match=message):
        main([f"checkpoint={trained}", f"out={tmp_path / 'out'}", *args])
    assert files_under(trained) == before and not list(tmp_path.iterdir())


@pytest.mark.slow
def test_resume_overrides_are_checked_too(tmp_path, trained):
    proc = bezlab_train([f"resume={trained}", "frames=512", "sim.substepz=4"], tmp_path)
    assert proc.returncode != 0 and "substepz" in proc.stderr
    assert checkpoint.load(trained)["frames"] == 256


# ---------------------------------------------------------------- 3-6, 13: make_env and the env
@pytest.mark.parametrize("kwargs, message", [
    ({"device": "cuda"}, "live where its physics runs, here 'cpu'"),
    ({"sim": 3}, "sim is a config group and takes a mapping"),
    ({"sim": {"substepz": 4}}, "substepz"),
    ({"task": {"rewards": {"upright": {"weight": "big"}}}}, "task.rewards.upright.weight must be a number"),
    ({"robot": {"servo": {"legs": {"kp": "soft"}}}}, "robot.servo.legs.kp must be a number"),
    ({"num_envs": 0}, "num_envs must be a positive integer"),
])
def test_make_env_refuses_bad_input_naming_it(tmp_path, monkeypatch, kwargs, message):
    import bezlab

    monkeypatch.chdir(tmp_path)
    kwargs = {"num_envs": 2, **kwargs}
    with pytest.raises(ValueError, match=message):
        bezlab.make_env("walk", kwargs.pop("num_envs"), **kwargs)
    assert list(tmp_path.iterdir()) == []


def test_make_env_takes_the_task_by_keyword():
    import bezlab

    assert bezlab.make_env(task="kick", num_envs=2).task.uses_ball


@pytest.mark.parametrize("bad_action, message", [
    (torch.zeros(2, 12), r"shape \[N, 18\] = \[2, 18\], got shape \[2, 12\]"),
    (torch.zeros(2, 1, 18), r"got shape \[2, 1, 18\]"),
    (torch.zeros(2, 18, dtype=torch.int64), "got dtype torch.int64"),
])
def test_a_bad_action_is_refused_and_the_env_steps_on(tmp_path, monkeypatch, bad_action, message):
    import bezlab

    monkeypatch.chdir(tmp_path)
    env = bezlab.make_env("walk", 2)
    td = env.reset()
    with pytest.raises(ValueError, match=message):
        env.step(td.set("action", bad_action))
    out = env.step(td.set("action", torch.zeros(2, 18)))  # the env is still usable
    assert torch.isfinite(out["next", "observation"]).all()
    env.reset()
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("action, unstable", [
    (torch.zeros(2, 18, dtype=torch.float64), [False, False]),  # cast to float32, not an error
    (torch.tensor([[float("nan")] * 18, [0.0] * 18]), [True, False]),  # the NaN robot is reset
])
def test_float64_and_nan_actions_step_and_nothing_non_finite_leaves(tmp_path, monkeypatch, action, unstable):
    import bezlab

    monkeypatch.chdir(tmp_path)
    env = bezlab.make_env("walk", 2)
    out = env.step(env.reset().set("action", action))["next"]
    assert out["unstable"].squeeze(-1).tolist() == unstable
    assert torch.isfinite(out["observation"]).all() and torch.isfinite(out["reward"]).all()
    assert list(tmp_path.iterdir()) == []  # no MUJOCO_LOG.TXT


# ---------------------------------------------------------------- a NaN clip never reaches training
def test_a_nan_clip_is_refused_by_amp_training_and_the_judge(tmp_path, trained):
    from bezlab.motion.clip import load_clip

    clip = load_clip("walk")
    clip.joint_pos[5, 3] = float("nan")
    path = clip.save(tmp_path / "nan_walk.npz")
    run = tmp_path / "run"
    with pytest.raises(ValueError, match=r"joint_pos is not finite .*frame 5"):
        train(cheap_cfg("frames=128", "algo=amp", "task=jump", f"algo.amp.clips=[{path}]"), run)
    assert not (run / "checkpoint.pt").exists()
    with pytest.raises(SystemExit, match="joint_pos is not finite"):
        eval_main([f"checkpoint={trained}", "episodes=1", "style=true", f"clips=[{path}]"])


def test_merge_dotted_changes_adds_deletes_and_names_a_typo():
    from omegaconf import OmegaConf

    from bezlab.schema import merge_dotted

    cfg = merge_dotted(OmegaConf.create({"a": {"b": 1, "c": 2}}), ["a.b=3", "+a.d=4", "~a.c"], "this config")
    assert OmegaConf.to_container(cfg) == {"a": {"b": 3, "d": 4}}
    with pytest.raises(ValueError, match=r"unknown config key 'a\.x' \(not in this config; add it with \+a\.x="):
        merge_dotted(cfg, ["a.x=1"], "this config")
    with pytest.raises(ValueError, match="cannot delete 'a.c': this config has no such key"):
        merge_dotted(cfg, ["~a.c"], "this config")
