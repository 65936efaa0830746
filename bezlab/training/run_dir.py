"""A training run's directory: one writer at a time, and a resume that never loses history.

- `RunLock`: an exclusive `flock` on `<run>/.lock` while a run trains, so a resume started while
  the original still runs is refused instead of interleaving two writers' files. The kernel
  drops the lock when the process dies (even by kill -9), so a killed run never blocks a resume.
- `resumed_overrides`: the command line a resumed run is recomposed from (the run's own
  overrides, then the new ones on top), so group choices (`task=kick`, `algo=ppo_isaac`) and
  deletions (`~key`) mean the same as in the first run.
- `drop_logged_after`: CSV rows a killed run logged past its last checkpoint, removed once the
  resumed run is about to log those frames again.
"""

from __future__ import annotations

import fcntl
import os
from pathlib import Path

from bezlab.training import checkpoint

# overrides that belong to one invocation, never to the run: a resumed run does not inherit them
INVOCATION_KEYS = ("resume", "resume_force")


class RunLock:
    """`with RunLock(run_dir):` holds the run directory for this process or raises at once
    (`wait=True`: waits for the process that holds it)."""

    def __init__(self, run_dir: str | os.PathLike, wait: bool = False):
        self.path = Path(run_dir) / ".lock"
        self.wait = wait
        self._file = None

    def __enter__(self) -> RunLock:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        f = open(self.path, "a+")
        try:
            fcntl.flock(f, fcntl.LOCK_EX if self.wait else fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            f.seek(0)
            owner = f.read().strip() or "?"
            f.close()
            raise RuntimeError(f"{self.path.parent} is in use by another bezlab-train (pid {owner}); "
                               "wait for it to finish or stop it, then resume") from None
        f.seek(0)
        f.truncate()
        f.write(f"{os.getpid()}\n")
        f.flush()
        self._file = f
        checkpoint.remove_stale_temporaries(self.path.parent)  # left by a killed writer
        return self

    def __exit__(self, *exc) -> None:
        fcntl.flock(self._file, fcntl.LOCK_UN)
        self._file.close()


def override_key(override: str) -> str:
    """'+task.rewards.x.weight=1' -> 'task.rewards.x.weight'; '~key' -> 'key'."""
    return override.lstrip("~+").split("=", 1)[0]


def merge_overrides(saved: list[str], new: list[str]) -> list[str]:
    """`saved` with `new` on top: a new value of a key replaces the saved one (keeping a saved
    `+`, which added the key), and `~key` drops the saved override of that key."""
    merged = {override_key(o): o for o in saved}
    for o in new:
        key = override_key(o)
        old = merged.pop(key, None)
        if o.startswith("~"):
            if old is None or not old.startswith("+"):  # a key the config has: delete it
                merged[key] = o
        elif old is not None and old.startswith("+") and not o.startswith("+"):
            merged[key] = "+" + o  # the saved run added this key; it is still added
        else:
            merged[key] = o
    return list(merged.values())


def run_overrides(overrides: list[str]) -> list[str]:
    """What of a command line belongs to the run (saved with its checkpoints)."""
    return [o for o in overrides if override_key(o) not in INVOCATION_KEYS and not o.startswith("hydra.")]


GROUPS = ("task", "sim", "robot", "randomization", "algo", "logger", "curriculum", "experiment")


def resumed_config(resume: str, ckpt: dict, new: list[str], compose):
    """(config, overrides) of a resumed run. Recomposed by `compose(overrides)` from the run's own
    overrides (saved in its checkpoint, else in its `.hydra/overrides.yaml`) with `new` on top;
    for a run that saved neither (trained from Python), its saved config with `new` merged in,
    where a change of config group cannot be expressed and is refused."""
    from omegaconf import OmegaConf

    new = [o for o in new if not o.startswith("hydra.")]
    saved = ckpt.get("overrides")
    path = checkpoint.resolve(resume).parent / ".hydra" / "overrides.yaml"
    if saved is None and path.exists():
        saved = list(OmegaConf.load(path))
    if saved is not None:
        overrides = merge_overrides(run_overrides(list(saved)), new)
        return compose(overrides), overrides
    groups = [o for o in new if override_key(o) in GROUPS]
    if groups:
        raise ValueError(f"resume={resume}: this run saved no command line (it was trained from Python), so "
                         f"{groups} cannot be recomposed; resume without changing a config group")
    from bezlab.schema import merge_dotted

    return merge_dotted(OmegaConf.create(ckpt["config"]), new, "the run's config"), None


def drop_logged_after(log_dir: Path, frames: int) -> None:
    """Remove CSV metric rows logged after `frames` (a killed run's batches past its last
    checkpoint): the resumed run logs those frames again, and each step should appear once."""
    for path in Path(log_dir).rglob("*.csv"):
        lines = path.read_text().splitlines(keepends=True)
        kept = [line for line in lines if not line.strip() or _step(line) <= frames]
        if len(kept) != len(lines):
            path.write_text("".join(kept))


def _step(line: str) -> float:
    try:
        return float(line.split(",", 1)[0])
    except ValueError:  # a half-written line of a killed run
        return float("inf")


def check_resume_source(source: str, ckpt: dict, run_dir: Path, force: bool) -> None:
    """A resume from another file than the run's checkpoint.pt (an early backup, a stage file)
    would overwrite a later checkpoint.pt and cut the logs back: refuse unless `force`."""
    latest = Path(run_dir) / "checkpoint.pt"
    src = checkpoint.resolve(source)
    if force or not latest.exists() or src.resolve() == latest.resolve():
        return
    later = checkpoint.load(latest)
    if int(later.get("frames", 0)) > int(ckpt.get("frames", 0)):
        raise ValueError(
            f"resume={source} holds {ckpt.get('frames')} frames but {latest} holds {later['frames']}: resuming would "
            f"replace that later checkpoint and drop the logs after frame {ckpt.get('frames')}. Resume from "
            f"{latest.parent} instead, or add resume_force=true to do it anyway")
