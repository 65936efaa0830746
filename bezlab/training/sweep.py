"""Jobs of a Hydra sweep that know about each other: named job folders, skip-finished, and
experiments that start from their parent experiment's policy.

A sweep's job folder is named after its overrides (`kick_22__frames-1000000__seed-1`, the
`bezlab_job_subdir` resolver of conf/train.yaml), so a job can find any other job of the same
sweep from the overrides alone. An experiment with `experiment.init_from_parent: true` (the
thesis's "+ checkpoint") starts from the policy its `experiment.parent` trained with the same
other overrides: if that job has not finished, this job trains it first, in the parent's own
folder, and the parent's job, when its turn comes, finds itself finished and is skipped. The
dependency order is therefore resolved whatever order the launcher runs the jobs in; two
parallel jobs never train one folder at once (its lock is waited for).
"""

from __future__ import annotations

import re
from collections.abc import Callable
from pathlib import Path

from bezlab.training import checkpoint
from bezlab.training.run_dir import RunLock, override_key, run_overrides

EXPERIMENT = re.compile(r"^\+?\+?experiment=")
UNSAFE = re.compile(r"[^A-Za-z0-9_.\-]")


def job_subdir(overrides) -> str:
    """A sweep job's folder name: the experiment's name, then the other overrides sorted, as
    `key-value`, joined by "__" (`kick_22__frames-1000000__seed-1`); characters a Hydra override
    value cannot hold unquoted become "_", so the folder can be passed back as resume=<it>."""
    overrides = [str(o) for o in run_overrides(list(overrides or []))]
    names = [EXPERIMENT.sub("", o) for o in overrides if EXPERIMENT.match(o)]
    rest = sorted(o.lstrip("+").replace("=", "-", 1) for o in overrides if not EXPERIMENT.match(o))
    return UNSAFE.sub("_", "__".join(names + rest).replace("/", "-")) or "default"


def with_experiment(overrides: list[str], name: str) -> list[str]:
    """The same overrides with the experiment `name` instead of this one's."""
    return [f"+experiment={name}" if EXPERIMENT.match(o) else o for o in run_overrides(overrides)]


def finished(run_dir: Path, overrides: list[str], frames: int) -> bool | None:
    """True: run_dir holds the final checkpoint of this run (these overrides, `frames` reached);
    False: an unfinished checkpoint of it; None: no checkpoint. Another run's checkpoint is an
    error (a sweep launched again into a folder that holds something else)."""
    if not (run_dir / "checkpoint.pt").exists():
        return None
    done = checkpoint.load(run_dir)
    if done.get("overrides") != run_overrides(overrides):
        raise ValueError(f"{run_dir} holds another run (overrides {done.get('overrides')}); choose a new "
                         "hydra.run.dir / hydra.sweep.dir, or resume=<that run>")
    return bool(done.get("final")) and int(done["frames"]) >= frames


def wait_until_free(run_dir: Path) -> None:
    """Block while another job of the sweep holds run_dir (e.g. trains it as a parent)."""
    if (run_dir / ".lock").exists():
        with RunLock(run_dir, wait=True):
            pass


def parent_checkpoint(cfg, overrides: list[str], sweep_dir: Path | None,
                      run: Callable[[object, Path, list[str]], object], compose) -> str:
    """The final checkpoint of this experiment's parent in the same sweep, trained first by
    `run(parent_cfg, parent_dir, parent_overrides)` if it is not there yet."""
    exp = cfg.experiment
    parent = exp.get("parent")
    if not parent:
        raise ValueError(f"experiment {exp.get('name')} has init_from_parent: true but no experiment.parent")
    if sweep_dir is None:
        raise ValueError(f"experiment {exp.get('name')} starts from {parent}'s policy: give init_from=<a run of "
                         f"{parent}>, or run both in one sweep (bezlab-train -m '+experiment={parent},{exp.name}')")
    parent_overrides = with_experiment(overrides, parent)
    parent_dir = Path(sweep_dir) / job_subdir(parent_overrides)
    parent_cfg = compose(parent_overrides)
    wait_until_free(parent_dir)
    if not finished(parent_dir, parent_overrides, int(parent_cfg.frames)):
        print(f"{exp.name} starts from {parent}'s policy: training {parent} first, in {parent_dir}")
        run(parent_cfg, parent_dir, parent_overrides)
    return str(parent_dir / "checkpoint.pt")

