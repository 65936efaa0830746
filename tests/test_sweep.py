"""Sweeps whose jobs know each other: named job folders, a sweep launched again skips what is
finished and continues what is not, and a child experiment that starts from its parent's policy
gets it from the same sweep, whatever order the jobs are listed in."""

from __future__ import annotations

import pytest

from bezlab.training import checkpoint
from bezlab.training.sweep import job_subdir, with_experiment
from helpers import bezlab_train

CHEAP = ["num_envs=8", "algo.horizon=8", "algo.minibatch=64", "algo.hidden=[16,16]",
         "task.episode_length_s=0.5", "eval.episodes=0", "record.steps=0"]


def test_job_folders_are_named_by_their_overrides():
    assert job_subdir(["+experiment/kick=kick_22", "seed=1", "frames=1000"]) == "kick_22__frames-1000__seed-1"
    assert job_subdir(["seed=1", "+experiment/skills=kick", "hydra.launcher.n_jobs=2"]) == "skills-kick__seed-1"
    assert job_subdir(["algo.hidden=[16,16]"]) == "algo.hidden-_16_16_"  # usable as resume=<folder>
    assert job_subdir([]) == "default"
    assert with_experiment(["+experiment/kick=kick_22", "seed=1"], "kick_21") == ["+experiment/kick=kick_21", "seed=1"]


@pytest.mark.slow
def test_a_sweep_launched_again_skips_finished_jobs_and_continues_unfinished_ones(tmp_path):
    sweep = tmp_path / "sweep"
    args = ["-m", *CHEAP, "frames=128", "seed=0,1", f"hydra.sweep.dir={sweep}"]
    first = bezlab_train(args, tmp_path)
    assert first.returncode == 0, first.stderr[-3000:]
    job0, job1 = (sweep / job_subdir([*CHEAP, "frames=128", f"seed={s}"]) for s in (0, 1))
    killed = checkpoint.load(job1)  # job 1 as if killed after its first checkpoint
    killed["final"], killed["frames"], killed["iteration"] = False, 64, 1
    checkpoint.save_atomic(killed, job1 / "checkpoint.pt")
    again = bezlab_train(args, tmp_path)
    assert again.returncode == 0, again.stderr[-3000:]
    assert f"already finished: {job0}" in again.stdout
    assert f"continuing the unfinished run in {job1} from 64 frames" in again.stdout
    assert "64 of 128 frames to go" in (job1 / "train.log").read_text()  # from its checkpoint, not from scratch
    assert checkpoint.load(job1)["final"] and checkpoint.load(job1)["frames"] == 128
    other = bezlab_train([*CHEAP, "frames=128", "seed=5", f"hydra.run.dir={job0}"], tmp_path)
    assert other.returncode != 0 and "holds another run" in other.stderr


@pytest.mark.slow
def test_a_job_resumed_with_a_change_is_still_the_sweep_s_job(tmp_path):
    """A job stopped in a sweep and resumed with a change (as the loc_bound stop advises:
    `resume=<run> algo.loc_bound=5`) is finished in its folder: the sweep launched again skips it
    instead of calling it another run, and the run keeps the change."""
    sweep = tmp_path / "sweep"
    args = ["-m", *CHEAP, "frames=128", "seed=0", f"hydra.sweep.dir={sweep}"]
    assert bezlab_train(args, tmp_path).returncode == 0
    job = sweep / job_subdir([*CHEAP, "frames=128", "seed=0"])
    stopped = checkpoint.load(job)  # as if it stopped itself after its first checkpoint
    stopped["final"], stopped["frames"], stopped["iteration"] = False, 64, 1
    checkpoint.save_atomic(stopped, job / "checkpoint.pt")
    resumed = bezlab_train([f"resume={job}", "algo.loc_bound=5"], tmp_path)
    assert resumed.returncode == 0, resumed.stderr[-3000:]
    assert checkpoint.load(job)["config"]["algo"]["loc_bound"] == 5
    again = bezlab_train(args, tmp_path)
    assert again.returncode == 0, again.stderr[-3000:]
    assert f"already finished: {job}" in again.stdout


@pytest.mark.slow
def test_a_child_experiment_trains_after_its_parent_in_one_sweep(tmp_path):
    """kick_22 ("21 + ... + checkpoint") starts from kick_21's policy; listed first, it trains
    kick_21 first, and kick_21's own job then finds itself finished."""
    sweep = tmp_path / "sweep"
    shared = [*CHEAP, "frames=128"]
    out = bezlab_train(["-m", "+experiment/kick=kick_22,kick_21", *shared, f"hydra.sweep.dir={sweep}"], tmp_path,
                       timeout=300)
    assert out.returncode == 0, out.stderr[-3000:]
    parent = sweep / job_subdir(["+experiment/kick=kick_21", *shared])
    child = sweep / job_subdir(["+experiment/kick=kick_22", *shared])
    assert "kick_22 starts from kick_21's policy: training kick_21 first" in out.stdout
    assert f"already finished: {parent}" in out.stdout
    first, second = checkpoint.load(parent), checkpoint.load(child)
    assert first["final"] and first["frames"] == 128 and first["config"]["experiment"]["name"] == "kick_21"
    assert second["config"]["init_from"] == str(parent / "checkpoint.pt")
    assert (parent / "checkpoint.pt").stat().st_mtime < (child / "checkpoint.pt").stat().st_mtime
    # a child alone, outside a sweep, is told where its parent's policy must come from
    alone = bezlab_train(["+experiment/kick=kick_22", *shared, f"hydra.run.dir={tmp_path / 'alone'}"], tmp_path)
    assert alone.returncode != 0 and "init_from=<a run of kick_21>" in alone.stderr
