"""Motion clips for Bez: format, files, interpolation (the sampler of AMP reference windows over
them is `bezlab.motion.sampler.TransitionSampler`).

A `MotionClip` is a robot trajectory at a fixed frame rate: the torso's pose (the free joint
"root": position of the torso origin, orientation (w, x, y, z)) and the 18 joint angles in
`JOINT_NAMES` order. Derived and stored with it: joint velocities, root linear and angular
velocities (world frame; central finite differences when not given) and the key points (feet,
hands: `kinematics.KEY_POINTS`) by forward kinematics on bezlab's MJCF.

Files are `.npz` (numpy, no pickle): `clip.save(path)`, `MotionClip.load(path)`; built-in clips
live in `bezlab/motion/data/` and load by name: `load_clip("jump")`.
"""

from __future__ import annotations

import json
import zipfile
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np
import torch

from bezlab.motion.features import amp_observation
from bezlab.motion.kinematics import (KEY_NAMES, BezKinematics, bez_model, quat_conj, quat_continuous,
                                      quat_log, quat_mul, quat_normalize, quat_slerp)
from bezlab.robot import constants as C

FORMAT_VERSION = 1
DATA_PACKAGE = "bezlab.motion"


def check_joint_names(names: Sequence[str]) -> None:
    """Raise ValueError unless `names` is exactly JOINT_NAMES (same names, same order)."""
    names = tuple(str(n) for n in names)
    if names == C.JOINT_NAMES:
        return
    unknown = [n for n in names if n not in C.JOINT_NAMES]
    missing = [n for n in C.JOINT_NAMES if n not in names]
    dup = sorted({n for n in names if names.count(n) > 1})
    parts = []
    if unknown:
        parts.append(f"unknown joints {unknown}")
    if missing:
        parts.append(f"missing joints {missing}")
    if dup:
        parts.append(f"repeated joints {dup}")
    if not parts:
        wrong = [f"{i}: {n!r} (expected {C.JOINT_NAMES[i]!r})" for i, n in enumerate(names) if n != C.JOINT_NAMES[i]]
        parts.append("joints out of order at " + ", ".join(wrong) + "; reorder the columns with "
                     "bezlab.motion.clip.reorder_joints")
    raise ValueError("motion clip joint_names must equal bezlab.robot.constants.JOINT_NAMES: "
                     + "; ".join(parts))


def reorder_joints(names: Sequence[str], joint_pos: np.ndarray) -> np.ndarray:
    """Columns of joint_pos [T, len(names)] rearranged into JOINT_NAMES order (all 18 needed)."""
    names = list(names)
    missing = [n for n in C.JOINT_NAMES if n not in names]
    if missing:
        raise ValueError(f"cannot reorder: missing joints {missing}")
    return np.asarray(joint_pos)[:, [names.index(n) for n in C.JOINT_NAMES]]


def _gradient(x: np.ndarray, dt: float) -> np.ndarray:
    if len(x) < 2:
        return np.zeros_like(x)
    return np.gradient(x, dt, axis=0, edge_order=2 if len(x) >= 3 else 1)


def angular_velocity(quat: np.ndarray, dt: float) -> np.ndarray:
    """World-frame angular velocity [T,3] of a quaternion track [T,4] by central differences."""
    T = len(quat)
    if T < 2:
        return np.zeros((T, 3))
    q = quat_continuous(quat)
    w = np.zeros((T, 3))
    # omega_world = log(q_b * conj(q_a)) / (t_b - t_a)
    w[1:-1] = quat_log(quat_mul(q[2:], quat_conj(q[:-2]))) / (2 * dt)
    w[0] = quat_log(quat_mul(q[1], quat_conj(q[0]))) / dt
    w[-1] = quat_log(quat_mul(q[-1], quat_conj(q[-2]))) / dt
    return w


@dataclass
class Frames:
    """Robot states at some times (interpolated from a clip): arrays [M, ...], world frame."""

    root_pos: np.ndarray
    root_quat: np.ndarray
    root_lin_vel: np.ndarray
    root_ang_vel: np.ndarray
    joint_pos: np.ndarray
    joint_vel: np.ndarray
    key_pos: np.ndarray

    def amp_observations(self, dtype: torch.dtype = torch.float32) -> torch.Tensor:
        return amp_observation(self.root_pos, self.root_quat, self.root_lin_vel, self.root_ang_vel,
                               self.joint_pos, self.joint_vel, self.key_pos, dtype=dtype)


@dataclass
class MotionClip:
    """A Bez motion at `fps` frames per second; T frames span (T - 1) / fps seconds.

    Required: fps, root_pos [T,3] (m, world), root_quat [T,4] (w,x,y,z), joint_pos [T,18].
    joint_names must equal JOINT_NAMES. Optional and derived when None: joint_vel [T,18],
    root_lin_vel [T,3], root_ang_vel [T,3] (world frame, central differences) and key_pos
    [T,K,3] (KEY_NAMES: feet, hands; forward kinematics of `bez_model(feet)`).
    """

    fps: float
    root_pos: np.ndarray
    root_quat: np.ndarray
    joint_pos: np.ndarray
    joint_names: tuple[str, ...] = C.JOINT_NAMES
    joint_vel: np.ndarray | None = None
    root_lin_vel: np.ndarray | None = None
    root_ang_vel: np.ndarray | None = None
    key_pos: np.ndarray | None = None
    name: str = "clip"
    feet: str = "flat"
    meta: dict = field(default_factory=dict)

    def __post_init__(self):
        check_joint_names(self.joint_names)
        self.joint_names = tuple(str(n) for n in self.joint_names)
        self.fps = float(self.fps)
        if not self.fps > 0:
            raise ValueError(f"motion clip {self.name!r}: fps must be > 0, got {self.fps}")
        self.root_pos = np.array(self.root_pos, dtype=float)
        self.root_quat = np.array(self.root_quat, dtype=float)
        self.joint_pos = np.array(self.joint_pos, dtype=float)
        T = len(self.joint_pos)
        for fname, arr, shape in (("root_pos", self.root_pos, (T, 3)), ("root_quat", self.root_quat, (T, 4)),
                                  ("joint_pos", self.joint_pos, (T, C.NUM_JOINTS))):
            if arr.shape != shape:
                raise ValueError(f"motion clip {self.name!r}: {fname} must have shape {shape}, got {arr.shape}")
        if T < 2:
            raise ValueError(f"motion clip {self.name!r} needs at least 2 frames, got {T}")
        with np.errstate(invalid="ignore"):  # NaNs are kept for the validator to report
            self.root_quat = quat_continuous(quat_normalize(self.root_quat))
        dt = 1.0 / self.fps
        if self.joint_vel is None:
            self.joint_vel = _gradient(self.joint_pos, dt)
        if self.root_lin_vel is None:
            self.root_lin_vel = _gradient(self.root_pos, dt)
        if self.root_ang_vel is None:
            with np.errstate(invalid="ignore"):
                self.root_ang_vel = angular_velocity(self.root_quat, dt)
        self.joint_vel = np.array(self.joint_vel, dtype=float)
        self.root_lin_vel = np.array(self.root_lin_vel, dtype=float)
        self.root_ang_vel = np.array(self.root_ang_vel, dtype=float)
        for fname, arr, shape in (("joint_vel", self.joint_vel, (T, C.NUM_JOINTS)),
                                  ("root_lin_vel", self.root_lin_vel, (T, 3)),
                                  ("root_ang_vel", self.root_ang_vel, (T, 3))):
            if arr.shape != shape:
                raise ValueError(f"motion clip {self.name!r}: {fname} must have shape {shape}, got {arr.shape}")
        if self.key_pos is None:
            with np.errstate(invalid="ignore"):
                self.key_pos = self.kinematics().key_points(self.qpos())
        self.key_pos = np.array(self.key_pos, dtype=float)
        if self.key_pos.shape != (T, len(KEY_NAMES), 3):
            raise ValueError(f"motion clip {self.name!r}: key_pos must have shape {(T, len(KEY_NAMES), 3)}, "
                             f"got {self.key_pos.shape}")

    # ------------------------------------------------------------------ basics
    @property
    def num_frames(self) -> int:
        return len(self.joint_pos)

    @property
    def dt(self) -> float:
        return 1.0 / self.fps

    @property
    def duration(self) -> float:
        return (self.num_frames - 1) / self.fps

    @property
    def times(self) -> np.ndarray:
        return np.arange(self.num_frames) / self.fps

    def kinematics(self) -> BezKinematics:
        return BezKinematics(bez_model(self.feet))

    def qpos(self) -> np.ndarray:
        """qpos rows [T, nq] of `bez_model(feet)` (root first, then joints)."""
        return self.kinematics().qpos(self.root_pos, self.root_quat, self.joint_pos)

    def qvel(self, model=None) -> np.ndarray:
        """qvel rows [T, nv] for `model` (default bez_model): free-joint angular velocity in the
        body frame, as MuJoCo has it."""
        from bezlab.motion.kinematics import quat_to_mat
        model = bez_model(self.feet) if model is None else model
        kin = BezKinematics(model)
        v = np.zeros((self.num_frames, model.nv))
        d = kin.root_dof
        v[:, d:d + 3] = self.root_lin_vel
        R = quat_to_mat(self.root_quat)
        v[:, d + 3:d + 6] = np.einsum("tji,tj->ti", R, self.root_ang_vel)
        v[:, kin.joint_dof] = self.joint_vel
        return v

    def state_at(self, times, model=None) -> tuple[np.ndarray, np.ndarray]:
        """(qpos [M, nq], qvel [M, nv]) of the clip at `times` for `model` (default bez_model; an
        env's model with a ball keeps the ball at its qpos0 and zero velocity): reference state
        initialisation, e.g. `BezSim.reset(ids, *clip.state_at(t, sim.model))`."""
        from bezlab.motion.kinematics import quat_to_mat
        model = bez_model(self.feet) if model is None else model
        kin = BezKinematics(model)
        f = self.at(np.atleast_1d(np.asarray(times, dtype=float)))
        qpos = kin.qpos(f.root_pos, f.root_quat, f.joint_pos)
        qvel = np.zeros((len(qpos), model.nv))
        d = kin.root_dof
        qvel[:, d:d + 3] = f.root_lin_vel
        qvel[:, d + 3:d + 6] = np.einsum("tji,tj->ti", quat_to_mat(f.root_quat), f.root_ang_vel)
        qvel[:, kin.joint_dof] = f.joint_vel
        return qpos, qvel

    def frames(self) -> Frames:
        """All frames, as stored."""
        return Frames(self.root_pos, self.root_quat, self.root_lin_vel, self.root_ang_vel,
                      self.joint_pos, self.joint_vel, self.key_pos)

    def amp_observations(self, dtype: torch.dtype = torch.float32) -> torch.Tensor:
        """AMP features of every frame, [T, AMP_OBS_DIM]."""
        return self.frames().amp_observations(dtype)

    # ------------------------------------------------------------------ interpolation
    def at(self, times) -> Frames:
        """States at arbitrary times (s, clamped to [0, duration]): linear interpolation of
        positions, velocities, joints and key points; slerp of the root orientation."""
        t = np.clip(np.asarray(times, dtype=float), 0.0, self.duration)
        shape = t.shape
        t = t.reshape(-1)
        x = t * self.fps
        i0 = np.clip(np.floor(x).astype(int), 0, self.num_frames - 2)
        a = x - i0
        i1 = i0 + 1

        def lerp(arr):
            w = a.reshape((-1,) + (1,) * (arr.ndim - 1))
            out = arr[i0] * (1 - w) + arr[i1] * w
            return out.reshape(shape + arr.shape[1:])

        quat = quat_slerp(self.root_quat[i0], self.root_quat[i1], a).reshape(shape + (4,))
        return Frames(lerp(self.root_pos), quat, lerp(self.root_lin_vel), lerp(self.root_ang_vel),
                      lerp(self.joint_pos), lerp(self.joint_vel), lerp(self.key_pos))

    def resample(self, fps: float) -> "MotionClip":
        """The clip at another frame rate (interpolated states; velocities re-derived)."""
        n = int(np.floor(self.duration * fps + 1e-9)) + 1
        f = self.at(np.arange(n) / fps)
        return MotionClip(fps, f.root_pos, f.root_quat, f.joint_pos, name=self.name, feet=self.feet,
                          meta=dict(self.meta))

    # ------------------------------------------------------------------ files
    def save(self, path: str | Path, extra: Mapping[str, np.ndarray] | None = None) -> Path:
        """Write the clip as .npz, whole or not at all; `extra` arrays (e.g. a recorded clip's
        servo targets) are stored beside its fields, which `load` ignores."""
        path = Path(path)
        if path.suffix != ".npz":
            path = path.with_suffix(".npz")
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(path.name + ".tmp")
        with open(tmp, "wb") as f:
            np.savez_compressed(
                f, format_version=np.int64(FORMAT_VERSION), fps=np.float64(self.fps),
                name=np.str_(self.name), feet=np.str_(self.feet), meta=np.str_(json.dumps(self.meta)),
                joint_names=np.array(self.joint_names), key_names=np.array(KEY_NAMES),
                root_pos=self.root_pos, root_quat=self.root_quat, joint_pos=self.joint_pos,
                joint_vel=self.joint_vel, root_lin_vel=self.root_lin_vel, root_ang_vel=self.root_ang_vel,
                key_pos=self.key_pos, **{k: np.asarray(v) for k, v in (extra or {}).items()})
        tmp.replace(path)
        return path

    @classmethod
    def load(cls, path: str | Path) -> "MotionClip":
        path = Path(path)
        not_a_clip = f"{path}: not a bezlab motion clip (the .npz archive of arrays MotionClip.save writes)"
        try:  # allow_pickle=False: what np.load cannot read as plain arrays is no clip, never unpickled
            z = np.load(path, allow_pickle=False)
        except (ValueError, OSError, EOFError, zipfile.BadZipFile):
            raise ValueError(not_a_clip) from None
        if not isinstance(z, np.lib.npyio.NpzFile):
            raise ValueError(f"{not_a_clip}; it holds a single array")
        with z:
            version = int(z["format_version"]) if "format_version" in z else 0
            if version > FORMAT_VERSION:
                raise ValueError(f"{path}: clip format {version} is newer than this bezlab ({FORMAT_VERSION})")
            missing = [k for k in ("fps", "joint_names", "root_pos", "root_quat", "joint_pos") if k not in z]
            if missing:
                raise ValueError(f"{path}: not a bezlab motion clip, missing {missing}")
            key_ok = "key_names" in z and tuple(str(k) for k in z["key_names"]) == KEY_NAMES
            opt = lambda k: np.array(z[k]) if k in z else None  # noqa: E731
            return cls(
                fps=float(z["fps"]), root_pos=z["root_pos"], root_quat=z["root_quat"],
                joint_pos=z["joint_pos"], joint_names=tuple(str(n) for n in z["joint_names"]),
                joint_vel=opt("joint_vel"), root_lin_vel=opt("root_lin_vel"),
                root_ang_vel=opt("root_ang_vel"), key_pos=opt("key_pos") if key_ok else None,
                name=str(z["name"]) if "name" in z else path.stem,
                feet=str(z["feet"]) if "feet" in z else "flat",
                meta=json.loads(str(z["meta"])) if "meta" in z else {})


def data_dir() -> Path:
    """Where the built-in clips live (`bezlab/motion/data`)."""
    return Path(str(resources.files(DATA_PACKAGE))) / "data"


def available_clips() -> list[str]:
    """Names of the built-in clips."""
    return sorted(p.stem for p in data_dir().glob("*.npz"))


def clip_file(name_or_path: str | Path) -> Path:
    """The file of a built-in clip by name ("jump") or of a clip path; a clear error if there is none."""
    p = Path(name_or_path)
    if p.suffix == ".npz" or p.exists() or p.parent != Path("."):
        if not p.exists():
            raise FileNotFoundError(f"no motion clip file {str(p)!r}")
        return p
    f = data_dir() / f"{name_or_path}.npz"
    if not f.exists():
        raise ValueError(f"unknown motion clip {str(name_or_path)!r}; built-in clips: {available_clips()} "
                         "(or give a path to a .npz file)")
    return f


def load_clip(name_or_path: str | Path, check: bool = False, robot=None, profile: str | None = None) -> MotionClip:
    """A built-in clip by name ("jump", "walk") or a clip file by path; with `check=True` it must
    also pass `bezlab.motion.validate.check_clip` for the `robot` profile (a robot config, named
    `profile` in messages; None: the default servos), a ValueError naming every problem otherwise
    (a NaN: its field, frame and joint)."""
    clip = MotionClip.load(clip_file(name_or_path))
    if check:
        from bezlab.motion.validate import check_clip
        check_clip(clip, robot=robot, profile=profile)
    return clip
