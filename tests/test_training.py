"""bezlab-train end to end: a tiny run's outputs, resuming a killed run, and learning itself.

Each test trains for a few seconds on small networks and few robots; the learning test's margins
were measured over seeds 0, 1 and 2, and the same test with algo.lr=0 fails them.
"""

from __future__ import annotations

import json
import math
import signal
import subprocess
import time
from pathlib import Path

import pytest
import torch
from omegaconf import OmegaConf

from bezlab.envs.factory import compose_config, env_from_config
from bezlab.evaluation.episodes import run_episodes
from bezlab.nn.models import make_actor_critic
from bezlab.report import read_scalar
from bezlab.train import train
from bezlab.training import checkpoint
from helpers import bezlab_train, bezlab_train_cmd

pytestmark = pytest.mark.slow  # trains policies: deselect with -m 'not slow'

# 16 robots x 16 steps = 256 frames a batch, one-second episodes, a small network
CHEAP = ["num_envs=16", "algo.horizon=16", "algo.minibatch=256", "algo.hidden=[32,32]",
         "task.episode_length_s=1.0"]
PER_BATCH = 16 * 16


# the timeout guards against a hang, not a speed: machines here differ up to 5x, and CI may share one
def run_bezlab_train(args: list[str], cwd: Path, timeout: float = 300) -> subprocess.CompletedProcess:
    proc = bezlab_train(args, cwd, timeout)
    assert proc.returncode == 0, f"bezlab-train failed ({proc.returncode}):\n{proc.stdout}\n{proc.stderr[-4000:]}"
    return proc


def norm_count(actor_state: dict) -> float:
    """The observation normaliser's sample count, a buffer inside the actor's state dict."""
    (key,) = [k for k in actor_state if k.endswith("count")]
    return float(actor_state[key])


def adam_steps(optim_state: dict) -> dict[int, float]:
    return {i: float(s["step"]) for i, s in optim_state["state"].items() if "step" in s}


# ---------------------------------------------------------------- a tiny run, every output
def test_tiny_train_subprocess_writes_checkpoint_eval_and_recording(tmp_path):
    from bezlab.viz.recorder import read_entities

    run = tmp_path / "run"
    frames = 4096
    run_bezlab_train([*CHEAP, f"frames={frames}", "eval.episodes=2", "record.steps=30",
                      f"hydra.run.dir={run}"], cwd=tmp_path)

    ckpt = checkpoint.load(run / "checkpoint.pt")
    assert {"actor", "critic", "optim", "frames", "iteration", "final", "config", "obs_dim"} <= set(ckpt)
    assert ckpt["frames"] == frames  # a whole number of batches: exactly the request
    assert ckpt["iteration"] == frames // PER_BATCH
    assert ckpt["final"] is True
    assert ckpt["config"]["num_envs"] == 16 and ckpt["config"]["algo"]["hidden"] == [32, 32]
    assert norm_count(ckpt["actor"]) == frames  # the normaliser saw every collected observation
    assert not list(run.glob(".checkpoint.pt.*"))  # no temporary files left beside it

    results = json.loads((run / "eval.json").read_text())
    assert results["task"] == "walk"
    for key in ("velocity_straight_m_s", "velocity_random_m_s", "pitch_deg", "fell_of_2"):
        assert key in results, key
        assert math.isfinite(results[key]), key
    assert 0 <= results["fell_of_2"] <= 2
    table = (run / "eval.md").read_text()
    assert "| velocity_straight_m_s |" in table and "| fell_of_2 |" in table

    entities = read_entities(run / "rollout.rrd")
    assert {"world/bez/torso", "plots/reward/velocity_forward", "plots/reward/total"} <= entities

    logs = {p.relative_to(run / "train" / "scalars").as_posix() for p in run.rglob("*.csv")}
    assert {"frames.csv", "episode/return.csv", "fps.csv", "loss/objective.csv"} <= logs
    steps = [step for step, _ in read_scalar(run, "frames")]
    assert steps == [PER_BATCH * (k + 1) for k in range(frames // PER_BATCH)]
    returns = read_scalar(run, "episode/return")
    assert returns and all(math.isfinite(v) for _, v in returns)  # one-second episodes did end


# ---------------------------------------------------------------- kill -9, then resume
def test_resume_after_kill_continues_from_saved_frames(tmp_path):
    run = tmp_path / "run"
    total = PER_BATCH * 200  # ~15 s of training on 2 cores: it is killed well before the end
    args = [*CHEAP, f"frames={total}", "checkpoint_every=1", "eval.episodes=0", "record.steps=0"]
    log = open(tmp_path / "first.out", "w")
    cmd, kw = bezlab_train_cmd([*args, f"hydra.run.dir={run}"], tmp_path, stdout=log, stderr=subprocess.STDOUT)
    first = subprocess.Popen(cmd, **kw)
    try:
        deadline = time.monotonic() + 240
        while time.monotonic() < deadline and first.poll() is None:
            if (run / "checkpoint.pt").exists() and checkpoint.load(run)["iteration"] >= 5:
                break
            time.sleep(0.05)
        assert first.poll() is None, ("the first run ended before it could be killed:\n"
                                      + (tmp_path / "first.out").read_text()[-3000:])
        first.send_signal(signal.SIGKILL)  # no chance to write a final checkpoint
    finally:
        if first.poll() is None:
            first.kill()
        first.wait(timeout=30)
        log.close()
    assert first.returncode == -signal.SIGKILL

    killed = checkpoint.load(run)  # what the disk held when it died, read after the kill
    saved_frames, saved_iteration = killed["frames"], killed["iteration"]
    assert killed["final"] is False
    assert 0 < saved_frames < total and saved_frames == saved_iteration * PER_BATCH
    assert norm_count(killed["actor"]) == saved_frames

    run_bezlab_train([*args, f"resume={run}"], cwd=tmp_path)  # Hydra's own files: tmp_path/outputs

    final = checkpoint.load(run)
    assert final["final"] is True
    assert final["frames"] == total
    assert final["iteration"] > saved_iteration
    # it went on from the saved frames, not from zero: only the missing batches were collected
    assert final["iteration"] == saved_iteration + (total - saved_frames) // PER_BATCH
    assert norm_count(final["actor"]) == total  # the normaliser's statistics were restored too
    # Adam's state was restored: each parameter's step count went on from the killed run's
    # (5 epochs x 1 minibatch of 256 per iteration), rather than restarting at 0
    steps_per_iteration = 5 * math.ceil(PER_BATCH / 256)
    before, after = adam_steps(killed["optim"]), adam_steps(final["optim"])
    assert before and set(after) == set(before)
    assert all(s == saved_iteration * steps_per_iteration for s in before.values())
    # the batches the killed run logged after its last checkpoint are logged once, by the resumed run
    steps = [int(float(line.split(",")[0])) for line in (run / "train" / "scalars" / "kl.csv").read_text().split()]
    assert steps == sorted(set(steps)) and steps[-1] == total
    new_steps = (final["iteration"] - saved_iteration) * steps_per_iteration
    assert after == {i: s + new_steps for i, s in before.items()}
    # the CSV logs of both processes land in the same files, covering every batch up to `total`
    steps = {step for step, _ in read_scalar(run, "frames")}
    assert steps == {PER_BATCH * (k + 1) for k in range(total // PER_BATCH)}


# ---------------------------------------------------------------- PPO learns something
# The walk task's forward-velocity reward alone, episodes of 1 s that a fall ends. The untrained
# policy (actions ~0) stands still: its deterministic return is ~-1.6. After 61440 frames (~12 s)
# the policy moves toward the goal (by lunging at it): 25.3 / 19.7 / 23.3 / 25.1 for seeds 0-3;
# the training episodes' mean return (first 5 vs last 5 logged) rose -6.3 -> 22.4, -15.5 -> 18.8,
# -16.4 -> 7.2, -13.7 -> 24.4. With algo.lr=0 both stay put (-1.6 -> -1.6; -16.2 -> -18.1), failing
# the test. At 40960 frames 1 seed in 8 had not found the lunge yet (-1.6 -> -0.8), so the run is
# longer than the least that usually works.
# (alive + upright rewards show no such rise: the untrained deterministic policy already stands.)
LEARN = ["num_envs=32", "frames=61440", "algo.horizon=16", "algo.minibatch=512", "algo.hidden=[64,64]",
         "algo.lr=3e-4", "task.episode_length_s=1.0", "checkpoint_every=1000", "eval.episodes=0",
         "record.steps=0"]
MARGIN = 5.0


def deterministic_return(cfg, actor, num_envs: int = 16) -> float:
    env = env_from_config(OmegaConf.merge(cfg, {"num_envs": num_envs}), seed=1234)
    return float(run_episodes(env, actor)["return"].mean())


def test_learning_raises_return(tmp_path, seed):
    cfg = compose_config("train", [*LEARN, f"seed={seed}"])
    cfg.task.rewards = OmegaConf.create({"velocity_forward": {"weight": 1.0}})
    cfg.task.terminations = OmegaConf.create({"fall": {"height": 0.275}})

    env = env_from_config(cfg)
    torch.manual_seed(cfg.seed)  # the untrained policy as train() builds it
    initial, _, _ = make_actor_critic(env.obs_dim, env.action_spec, cfg.algo)
    before = deterministic_return(cfg, initial)

    metrics = train(cfg, tmp_path / "run")
    assert metrics["frames"] == 61440
    ckpt = checkpoint.load(tmp_path / "run")
    trained, _, _ = make_actor_critic(ckpt["obs_dim"], env.action_spec, cfg.algo)
    trained.load_state_dict(ckpt["actor"])
    after = deterministic_return(cfg, trained)
    assert after > before + MARGIN, f"deterministic return {before:.2f} -> {after:.2f}"

    returns = [v for _, v in read_scalar(tmp_path / "run", "episode/return")]
    assert len(returns) >= 20
    early, late = sum(returns[:5]) / 5, sum(returns[-5:]) / 5
    assert late > early + MARGIN, f"training episode return {early:.2f} -> {late:.2f}"


def test_multisync_collector_trains_over_two_worker_processes(tmp_path):
    run = tmp_path / "run"
    proc = run_bezlab_train(CHEAP + ["frames=2048", "collector.kind=multisync", "collector.workers=2",
                                     "eval.episodes=0", "record.steps=0", f"hydra.run.dir={run}"], tmp_path)
    ckpt = checkpoint.load(run)
    assert ckpt["frames"] == 2048 and ckpt["iteration"] == 2048 // (2 * PER_BATCH)
    # each worker's robots are counted by the normaliser: 2 workers x 16 robots x 16 steps a batch
    assert norm_count(ckpt["actor"]) == 2048


def test_resume_drops_metric_rows_logged_after_the_checkpoint(tmp_path):
    from bezlab.training.run_dir import drop_logged_after

    (tmp_path / "scalars" / "loss").mkdir(parents=True)
    (tmp_path / "scalars" / "kl.csv").write_text("256,0.1\n512,0.2\n768,0.3\n")
    (tmp_path / "scalars" / "loss" / "critic.csv").write_text("256,1.0\n512,2.0\n")
    drop_logged_after(tmp_path, 512)  # the checkpoint held 512 frames; 768 is logged again
    assert (tmp_path / "scalars" / "kl.csv").read_text() == "256,0.1\n512,0.2\n"
    assert (tmp_path / "scalars" / "loss" / "critic.csv").read_text() == "256,1.0\n512,2.0\n"
