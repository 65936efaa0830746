"""Scripted keyframe motions: the "previous method" the thesis compares its policies with.

A motion is a list of keyframe times (s) and, for some of Bez's joints, the joint target (rad)
at each keyframe; between keyframes the target moves linearly. The file format is the team's
CSV (e.g. `rightkick.csv`): the first row is `time,<t0>,<t1>,...`, then one row per joint,
`<joint name>,<target at t0>,<target at t1>,...`, and optionally one `comment,<label>,...` row
naming the keyframes. Joints absent from the file hold the ready pose.

    motion = load_motion("rightkick")          # bezlab/motion/keyframes_data/rightkick.csv
    player = KeyframePlayer(motion, env)       # a policy-like callable: td -> td["action"]
    run_episodes(env, player)

The player turns targets into the env's actions, action = (target - ready pose) / action_scale
clipped to [-1, 1]; the env then adds the ready pose back, scales, and clips to the joint limits.
A motion whose targets stray further than `action_scale` from the ready pose is clipped, so the
player refuses an env with a smaller action_scale than `motion.required_action_scale()` unless
`clip=True` (bezlab-eval scripted=... raises task.action_scale to that value instead).
"""

from __future__ import annotations

import csv
import io
import math
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np
import torch

from bezlab.robot import constants as C

COMMENT_ROW = "comment"
DATA_PACKAGE, DATA_FOLDER = "bezlab.motion", "keyframes_data"  # the shipped motions (*.csv)


@dataclass(frozen=True)
class KeyframeMotion:
    """Keyframe times [K] (s, strictly increasing), the joints it moves (names) and their
    targets [K, J] (rad); `labels` names each keyframe (the CSV's comment row), or is empty."""

    name: str
    times: tuple[float, ...]
    joints: tuple[str, ...]
    targets: tuple[tuple[float, ...], ...]  # [K][J]
    labels: tuple[str, ...] = ()

    def __post_init__(self):
        unknown = [j for j in self.joints if j not in C.JOINT_NAMES]
        if unknown:
            raise ValueError(f"motion {self.name!r} names unknown joints {unknown}; "
                             f"Bez's joints are: {', '.join(C.JOINT_NAMES)}")
        dup = sorted({j for j in self.joints if self.joints.count(j) > 1})
        if dup:
            raise ValueError(f"motion {self.name!r} lists joints more than once: {dup}")
        if not self.times:
            raise ValueError(f"motion {self.name!r} has no keyframes")
        if any(not math.isfinite(t) for t in self.times) or any(
                b <= a for a, b in zip(self.times, self.times[1:])):
            raise ValueError(f"motion {self.name!r}: keyframe times must be finite and strictly "
                             f"increasing, got {list(self.times)}")
        if len(self.targets) != len(self.times) or any(len(r) != len(self.joints) for r in self.targets):
            raise ValueError(f"motion {self.name!r}: targets must be [{len(self.times)} keyframes] x "
                             f"[{len(self.joints)} joints]")
        if self.labels and len(self.labels) != len(self.times):
            raise ValueError(f"motion {self.name!r}: {len(self.labels)} labels for {len(self.times)} keyframes")

    @property
    def duration(self) -> float:
        """Time of the last keyframe (s)."""
        return self.times[-1]

    def pose(self, base=None) -> np.ndarray:
        """Full 18-joint targets at every keyframe [K, 18] (JOINT_NAMES order); joints the motion
        does not move take `base` (default: the ready pose)."""
        base = np.asarray(C.ready_pose_vector() if base is None else base, dtype=np.float64)
        out = np.repeat(base[None], len(self.times), axis=0)
        out[:, [C.joint_index(j) for j in self.joints]] = np.asarray(self.targets, dtype=np.float64)
        return out

    def required_action_scale(self) -> float:
        """The largest distance of any target from the ready pose (rad): the smallest
        task.action_scale that plays the motion unclipped."""
        ready = np.asarray(C.ready_pose_vector())
        return float(np.abs(self.pose() - ready).max())

    # ---------------------------------------------------------------- CSV
    @classmethod
    def from_csv(cls, text: str, name: str = "motion") -> "KeyframeMotion":
        """Parse the team's CSV format (see the module docstring)."""
        rows = [[c.strip() for c in r] for r in csv.reader(io.StringIO(text))]
        rows = [r for r in rows if any(r)]
        if not rows or rows[0][0].lower() != "time":
            raise ValueError(f"motion {name!r}: the first row must be 'time,<t0>,<t1>,...'")
        k = len(rows[0]) - 1
        times = _numbers(rows[0][1:], name, "time")
        joints, targets, labels = [], [], ()
        for r in rows[1:]:
            if len(r) - 1 != k:
                raise ValueError(f"motion {name!r}: row {r[0]!r} has {len(r) - 1} values for {k} keyframes")
            if r[0].lower() == COMMENT_ROW:
                labels = tuple(r[1:])
                continue
            joints.append(r[0])
            targets.append(_numbers(r[1:], name, r[0]))
        unknown = [j for j in joints if j not in C.JOINT_NAMES]
        if unknown:
            raise ValueError(f"motion {name!r} names unknown joints {unknown}; "
                             f"Bez's joints are: {', '.join(C.JOINT_NAMES)}")
        return cls(name, tuple(times), tuple(joints),
                   tuple(zip(*targets)) if joints else tuple(() for _ in times), labels)

    def to_csv(self) -> str:
        """The motion in the team's CSV format; `from_csv(to_csv())` gives it back."""
        out = io.StringIO()
        w = csv.writer(out, lineterminator="\n")
        w.writerow(["time", *(repr(float(t)) for t in self.times)])
        for j, joint in enumerate(self.joints):
            w.writerow([joint, *(repr(float(row[j])) for row in self.targets)])
        if self.labels:
            w.writerow([COMMENT_ROW, *self.labels])
        return out.getvalue()


def _numbers(cells: list[str], name: str, row: str) -> list[float]:
    try:
        return [float(c) for c in cells]
    except ValueError:
        raise ValueError(f"motion {name!r}: row {row!r} has a value that is not a number: {cells}") from None


def read_motion(path: str | Path) -> KeyframeMotion:
    """A motion from a CSV file anywhere on disk."""
    path = Path(path)
    return KeyframeMotion.from_csv(path.read_text(), name=path.stem)


def write_motion(motion: KeyframeMotion, path: str | Path) -> None:
    Path(path).write_text(motion.to_csv())


def available_motions() -> list[str]:
    """Names of the motions shipped with bezlab (bezlab/motion/keyframes_data/*.csv)."""
    data = resources.files(DATA_PACKAGE) / DATA_FOLDER
    return sorted(p.name[:-4] for p in data.iterdir() if p.name.endswith(".csv"))


def load_motion(name: str) -> KeyframeMotion:
    """A motion shipped with bezlab, by name (e.g. "rightkick")."""
    if name not in available_motions():
        raise ValueError(f"unknown motion {name!r}; available: {available_motions()}")
    text = (resources.files(DATA_PACKAGE) / DATA_FOLDER / f"{name}.csv").read_text()
    return KeyframeMotion.from_csv(text, name=name)


# ---------------------------------------------------------------- playback
class KeyframePlayer:
    """Plays a motion on every robot of a BezEnv, each on its own clock (env.episode_step).

    `targets(t)` [N, 18]: the joint targets at times t [N] (s): linear between keyframes, the
    last keyframe held after the end; before the first keyframe the target moves linearly from
    the ready pose at t = 0 (`from_ready`, the robot starts there) or holds the first keyframe.
    Called with a TensorDict, it writes the action of the coming control step: the one whose
    targets are those of the step's end, t = (episode_step + 1) * control_dt. `bind(env)` points
    it at another env (an evaluation that builds several).
    """

    def __init__(self, motion: KeyframeMotion, env=None, from_ready: bool = True, clip: bool = False):
        self.motion, self.clip, self.env = motion, clip, None
        times, pose = list(motion.times), motion.pose()
        ready = np.asarray(C.ready_pose_vector())
        if from_ready and times[0] > 0:
            times, pose = [0.0, *times], np.concatenate([ready[None], pose])
        self.times = torch.tensor(times, dtype=torch.float64)
        self.pose = torch.tensor(pose, dtype=torch.float64)
        self.ready = torch.tensor(ready, dtype=torch.float64)
        if env is not None:
            self.bind(env)

    def bind(self, env) -> "KeyframePlayer":
        """Play on `env` from now on; refuses an action_scale that would clip the motion."""
        need = self.motion.required_action_scale()
        if not self.clip and need > env.action_scale + 1e-6:
            raise ValueError(f"motion {self.motion.name!r} moves joints up to {need:.3f} rad from the ready "
                             f"pose but task.action_scale is {env.action_scale}: raise task.action_scale "
                             f"to at least {need:.3f}, or pass clip=True")
        self.env = env
        return self

    def targets(self, t: torch.Tensor) -> torch.Tensor:
        """Joint targets [N, 18] (rad) at times t [N] (s)."""
        t = torch.as_tensor(t, dtype=torch.float64).reshape(-1)
        ts = self.times
        if len(ts) == 1:
            return self.pose[[0] * len(t)].float()
        t = t.clamp(ts[0], ts[-1])
        hi = torch.searchsorted(ts, t, right=True).clamp(1, len(ts) - 1)
        lo = hi - 1
        w = ((t - ts[lo]) / (ts[hi] - ts[lo])).clamp(0, 1)[:, None]
        return (self.pose[lo] * (1 - w) + self.pose[hi] * w).float()

    def actions(self, t: torch.Tensor, action_scale: float | None = None) -> torch.Tensor:
        """Env actions [N, 18] whose targets are `targets(t)` (before the env's joint-limit clip)."""
        scale = self.env.action_scale if action_scale is None else action_scale
        return ((self.targets(t).double() - self.ready) / scale).clamp(-1, 1).float()

    def __call__(self, td):
        if self.env is None:
            raise RuntimeError("KeyframePlayer is not bound to an env: KeyframePlayer(motion, env) or .bind(env)")
        t = (self.env.episode_step.double() + 1) * self.env.sim.control_dt
        td.set("action", self.actions(t))
        return td


# Task overrides a shipped motion is evaluated under (bezlab-eval scripted=<name>), measured in
# this sim: rightkick's right foot swings along y = -0.03 m (its centre when it meets the ball),
# so the ball sits there, 0.175 m ahead as in the team's kick code.
SCRIPTED_TASK_OVERRIDES: dict[str, list[str]] = {
    "rightkick": ["task.params.ball_distance=0.175", "task.params.ball_lateral=-0.03"],
}
