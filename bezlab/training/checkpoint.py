"""Checkpoints written atomically: a temporary file in the same directory, then `os.replace`,
so a crash mid-write leaves the previous checkpoint intact and never a half-written one.

Checkpoints are read with `torch.load(weights_only=True)`: tensors, numbers, strings and plain
containers only, so a crafted file cannot run code when it is loaded (or merely scanned by
`bezlab-report`)."""

from __future__ import annotations

import os
import pickle
import re
import tempfile
import zipfile
from pathlib import Path

import torch

TMP_GLOB = ".*.tmp"  # what save_atomic leaves behind when the process is killed mid-write


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def save_atomic(obj, path: str | os.PathLike) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            torch.save(obj, f)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; a checkpoint is an ordinary file
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def remove_stale_temporaries(folder: str | os.PathLike) -> list[Path]:
    """Delete the temporary files of writes that a killed process never finished (call it
    while holding the run's lock, so no live writer's file is removed)."""
    stale = [p for p in Path(folder).glob(TMP_GLOB) if p.is_file()]
    for p in stale:
        p.unlink(missing_ok=True)
    return stale


def resolve(path: str | os.PathLike) -> Path:
    """A checkpoint file from a file or a run directory (its checkpoint.pt)."""
    path = Path(path)
    return path / "checkpoint.pt" if path.is_dir() else path


def load(path: str | os.PathLike) -> dict:
    """The checkpoint dict at `path` (a file or a run directory); a clear error for anything
    that is not one: a missing file, a file that is not a torch checkpoint, or one that holds
    objects other than tensors and plain containers (refused unread, never executed)."""
    path = resolve(path)
    if not path.exists():
        raise FileNotFoundError(f"no checkpoint at {path}")
    if not zipfile.is_zipfile(path):  # torch.save writes a zip archive
        raise ValueError(f"{path} is not a readable torch checkpoint: not a zip archive from torch.save")
    try:
        ckpt = torch.load(path, map_location="cpu", weights_only=True)
    except pickle.UnpicklingError as err:
        found = re.search(r"Unsupported global: GLOBAL (\S+)", str(err))
        raise ValueError(f"{path} is not a safe bezlab checkpoint: it holds objects other than tensors and "
                         f"plain containers ({found.group(1) if found else 'an unknown object'}), and was not "
                         "loaded") from None
    except (RuntimeError, EOFError, OSError) as err:
        raise ValueError(f"{path} is not a readable torch checkpoint: {type(err).__name__} "
                         f"{str(err).splitlines()[0][:200] if str(err) else ''}") from None
    if not isinstance(ckpt, dict):
        raise ValueError(f"{path} holds a {type(ckpt).__name__}, not a bezlab checkpoint dict")
    return ckpt
