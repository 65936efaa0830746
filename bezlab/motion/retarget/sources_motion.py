"""The human motion that `bezlab.motion.retarget.sources` readers produce: `HumanMotion` (named key points
over time, metres, z up), its key-point names and the rotation helpers the readers share.

Kept apart from the readers so that each format's module (`bezlab.motion.retarget.sources` for DeepMimic,
`bezlab.motion.retarget.sources_bvh`) can import it without importing the other.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from bezlab.motion.kinematics import quat_to_mat

# Key points of a HumanMotion. Optional ones (heels, toes, head) may be missing.
SIDES = ("left", "right")
LEG_POINTS = ("hip", "knee", "ankle", "toe", "heel")
ARM_POINTS = ("shoulder", "elbow", "hand")
KEY_POINTS: tuple[str, ...] = (("pelvis", "neck", "head")
                               + tuple(f"{s}_{p}" for s in SIDES for p in LEG_POINTS + ARM_POINTS))
REQUIRED_POINTS: tuple[str, ...] = ("pelvis", "neck") + tuple(
    f"{s}_{p}" for s in SIDES for p in ("hip", "knee", "ankle", "shoulder", "elbow", "hand"))

# What bezlab-retarget reads, for the errors that name a file it cannot read.
SOURCE_FORMATS = "DeepMimic JSON motion files (humanoid3d_*.txt) or BVH motion capture (.bvh)"


def read_source_text(path: str | Path) -> str:
    """A source clip's text; a binary file is a ValueError naming it and the formats accepted."""
    try:
        return Path(path).read_text()
    except UnicodeDecodeError:
        raise ValueError(f"{path}: not a text file; bezlab-retarget reads {SOURCE_FORMATS}") from None


# y up (DeepMimic, BVH) -> z up, x forward kept: a +90 degree rotation about x, (x, y, z) -> (x, -z, y).
Y_UP_TO_Z_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])


@dataclass
class HumanMotion:
    """Key-point positions [T, 3] (metres, world, z up) at `fps` frames per second."""

    fps: float
    points: dict[str, np.ndarray]
    name: str = "human"
    source: str = ""
    meta: dict = field(default_factory=dict)

    def __post_init__(self):
        self.fps = float(self.fps)
        self.points = {k: np.asarray(v, dtype=float) for k, v in self.points.items()}
        missing = [k for k in REQUIRED_POINTS if k not in self.points]
        if missing:
            raise ValueError(f"human motion {self.name!r} lacks key points {missing}")
        T = {v.shape for v in self.points.values()}
        if len(T) != 1 or len(next(iter(T))) != 2 or next(iter(T))[1] != 3:
            raise ValueError(f"human motion {self.name!r}: key points must all be [T, 3], got {sorted(T)}")
        if self.num_frames < 2:
            raise ValueError(f"human motion {self.name!r} needs at least 2 frames")
        for k, v in self.points.items():
            if not np.isfinite(v).all():
                raise ValueError(f"human motion {self.name!r}: key point {k} is not finite")

    @property
    def num_frames(self) -> int:
        return len(self.points["pelvis"])

    @property
    def duration(self) -> float:
        return (self.num_frames - 1) / self.fps

    def __getitem__(self, key: str) -> np.ndarray:
        return self.points[key]

    def has(self, key: str) -> bool:
        return key in self.points

    def trim(self, start: float | None = None, end: float | None = None) -> "HumanMotion":
        """The frames between `start` and `end` seconds (inclusive, clamped)."""
        i0 = 0 if start is None else int(np.clip(math.floor(start * self.fps + 1e-9), 0, self.num_frames - 1))
        i1 = self.num_frames - 1 if end is None else int(np.clip(math.ceil(end * self.fps - 1e-9), 0, self.num_frames - 1))
        if i1 - i0 < 1:
            raise ValueError(f"--start {start} / --end {end} leave fewer than 2 frames of the "
                             f"{self.duration:.3f} s clip {self.name!r}")
        return HumanMotion(self.fps, {k: v[i0:i1 + 1] for k, v in self.points.items()}, self.name, self.source,
                           {**self.meta, "trim": [i0 / self.fps, i1 / self.fps]})

    def at(self, times) -> dict[str, np.ndarray]:
        """Key points at arbitrary times (s, clamped to the clip): cubic Hermite interpolation
        with central-difference tangents (C1, so interpolated velocities have no jumps)."""
        t = np.clip(np.asarray(times, dtype=float), 0.0, self.duration) * self.fps
        i0 = np.clip(np.floor(t).astype(int), 0, self.num_frames - 2)
        u = (t - i0)[:, None]
        h00, h10 = 2 * u ** 3 - 3 * u ** 2 + 1, u ** 3 - 2 * u ** 2 + u
        h01, h11 = -2 * u ** 3 + 3 * u ** 2, u ** 3 - u ** 2
        out = {}
        for k, p in self.points.items():
            m = np.gradient(p, axis=0)  # per frame
            out[k] = h00 * p[i0] + h10 * m[i0] + h01 * p[i0 + 1] + h11 * m[i0 + 1]
        return out


def resample_uniform(times: np.ndarray, points: dict[str, np.ndarray], fps: float) -> dict[str, np.ndarray]:
    """Key points sampled at non-uniform `times` -> uniform frames at `fps` (linear)."""
    n = int(math.floor((times[-1] - times[0]) * fps + 1e-9)) + 1
    t = times[0] + np.arange(n) / fps
    return {k: np.stack([np.interp(t, times, v[:, a]) for a in range(3)], axis=1) for k, v in points.items()}


# ----------------------------------------------------------------------------- rotations
def quat_to_matrix(q: np.ndarray) -> np.ndarray:
    """Rotation matrices [..., 3, 3] of quaternions (w, x, y, z) [..., 4] (normalised here)."""
    q = np.asarray(q, dtype=float)
    return quat_to_mat(q / np.linalg.norm(q, axis=-1, keepdims=True))


def axis_rotation(axis: str, angle: np.ndarray) -> np.ndarray:
    """Rotations [N, 3, 3] about a principal axis ("x", "y", "z") by angles [N] (rad)."""
    angle = np.asarray(angle, dtype=float)
    c, s = np.cos(angle), np.sin(angle)
    o, z = np.ones_like(angle), np.zeros_like(angle)
    if axis == "x":
        rows = [[o, z, z], [z, c, -s], [z, s, c]]
    elif axis == "y":
        rows = [[c, z, s], [z, o, z], [-s, z, c]]
    elif axis == "z":
        rows = [[c, -s, z], [s, c, z], [z, z, o]]
    else:
        raise ValueError(f"unknown axis {axis!r}")
    return np.stack([np.stack(r, -1) for r in rows], -2)

