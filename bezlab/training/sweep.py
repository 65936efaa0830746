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
from bezlab.training.run_dir import RunLock, run_overrides

EXPERIMENT = re.compile(r"^\+{0,2}experiment(/[\w-]+)?=")  # +experiment/<family>=<name>
UNSAFE = re.compile(r"[^A-Za-z0-9_.\-]")


def job_subdir(overrides) -> str:
    """A sweep job's folder name: the experiment's name, then the other overrides sorted, as
    `key-value`, joined by "__" (`kick_22__frames-1000000__seed-1`); characters a Hydra override
    value cannot hold unquoted become "_", so the folder can be passed back as resume=<it>."""
    overrides = [str(o) for o in run_overrides(list(overrides or []))]
    names = [experiment_label(o) for o in overrides if EXPERIMENT.match(o)]
    rest = sorted(o.lstrip("+").replace("=", "-", 1) for o in overrides if not EXPERIMENT.match(o))
    return UNSAFE.sub("_", "__".join(names + rest).replace("/", "-")) or "default"


def experiments() -> list[str]:
    """Every experiment as `<family>/<name>` (conf/experiment/<family>/<name>.yaml), e.g. kick/kick_12."""
    from bezlab.envs.factory import config_dir

    root = config_dir() / "experiment"
    return sorted(f"{p.parent.name}/{p.stem}" for p in root.glob("*/*.yaml"))


def experiment_override(experiment: str) -> str:
    """`kick/kick_12` -> `+experiment/kick=kick_12`, the command-line choice of an experiment."""
    if "/" not in experiment:
        raise ValueError(f"experiment {experiment!r}: name it <family>/<name>, one of {experiments()}")
    family, name = experiment.split("/", 1)
    return f"+experiment/{family}={name}"


def family_of(overrides: list[str]) -> str | None:
    """The experiment family an override list chooses from (`+experiment/kick=...` -> kick)."""
    for o in overrides:
        m = EXPERIMENT.match(o)
        if m and m.group(1):
            return m.group(1)[1:]
    return None


def experiment_label(override: str) -> str:
    """`+experiment/kick=kick_22` -> kick_22, `+experiment/skills=kick` -> skills-kick: the
    experiment's name, with its family in front unless the name already starts with it."""
    m = EXPERIMENT.match(override)
    family, name = (m.group(1) or "/")[1:], override[m.end():]
    return name if not family or name.startswith(family) else f"{family}-{name}"


def with_experiment(overrides: list[str], name: str) -> list[str]:
    """The same overrides with the experiment `name` (`kick_21` in this one's family, or
    `<family>/<name>`) instead of this one's."""
    overrides = run_overrides(overrides)
    chosen = name if "/" in name else f"{family_of(overrides)}/{name}"
    return [experiment_override(chosen) if EXPERIMENT.match(o) else o for o in overrides]


def saved_run(run_dir: Path, overrides: list[str]) -> dict | None:
    """The checkpoint run_dir holds of this run (these overrides, or the ones it was first
    launched with before a resume changed it), None if it holds none. Another run's checkpoint
    is an error (a sweep launched again into a folder that holds something else)."""
    if not (run_dir / "checkpoint.pt").exists():
        return None
    saved = checkpoint.load(run_dir)
    if run_overrides(overrides) not in (saved.get("overrides"), saved.get("launched")):
        raise ValueError(f"{run_dir} holds another run (overrides {saved.get('overrides')}); choose a new "
                         "hydra.run.dir / hydra.sweep.dir, or resume=<that run>")
    return saved


def is_finished(saved: dict | None, frames: int) -> bool:
    """A saved run is finished: its final checkpoint, `frames` reached."""
    return saved is not None and bool(saved.get("final")) and int(saved["frames"]) >= frames


def wait_until_free(run_dir: Path) -> None:
    """Block while another job of the sweep holds run_dir (e.g. trains it as a parent)."""
    if (run_dir / ".lock").exists():
        try:
            with RunLock(run_dir):  # free: nothing to wait for
                return
        except RuntimeError as busy:
            print(f"waiting: {busy}")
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
        family = family_of(overrides) or "<family>"
        raise ValueError(f"experiment {exp.get('name')} starts from {parent}'s policy: give init_from=<a run of "
                         f"{parent}>, or run both in one sweep (bezlab-train -m '+experiment/{family}="
                         f"{parent.split('/')[-1]},{str(exp.get('name')).split('/')[-1]}')")
    parent_overrides = with_experiment(overrides, parent)
    parent_dir = Path(sweep_dir) / job_subdir(parent_overrides)
    parent_cfg = compose(parent_overrides)
    wait_until_free(parent_dir)
    if not is_finished(saved_run(parent_dir, parent_overrides), int(parent_cfg.frames)):
        print(f"{exp.name} starts from {parent}'s policy: training {parent} first, in {parent_dir}")
        run(parent_cfg, parent_dir, parent_overrides)
    return str(parent_dir / "checkpoint.pt")

