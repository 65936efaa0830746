"""The sampler of AMP reference windows: random k-state windows of motion clips at the env's
control rate, as AMP features, for the discriminator's "expert" side."""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np
import torch

from bezlab.motion.clip import MotionClip, load_clip
from bezlab.motion.features import AMP_OBS_DIM
from bezlab.robot import constants as C


class TransitionSampler:
    """Random AMP windows from reference clips at the env's control rate.

    A window is k states at t, t + dt, ..., t + (k-1) dt, with t uniform over the clip (the clip
    drawn in proportion to `weights`, by default its number of window start times, i.e. its
    length). States between frames are interpolated (`MotionClip.at`). `sample(n)` returns the
    windows' AMP features as torch tensors [n, k * AMP_OBS_DIM] (frames concatenated oldest first,
    as the policy's (s, s') pairs are), or [n, k, AMP_OBS_DIM] with `flatten=False`.
    Every clip must pass `bezlab.motion.validate.check_clip` (finite, within joint limits and servo
    speeds, ...) unless `check=False`; `robot` (a robot config) sets the servo profile it is judged by
    (`profile` names it in the message).
    """

    def __init__(self, clips: Sequence[MotionClip | str] | MotionClip | str, dt: float = 1 / C.CONTROL_HZ,
                 k: int = 2, weights: Sequence[float] | None = None, seed: int | None = None,
                 dtype: torch.dtype = torch.float32, device: str | torch.device = "cpu", check: bool = True,
                 robot=None, profile: str | None = None):
        if isinstance(clips, (MotionClip, str, Path)):
            clips = [clips]
        self.clips = [c if isinstance(c, MotionClip) else load_clip(c) for c in clips]
        if check:  # a NaN or implausible clip never reaches a discriminator (ValueError naming it)
            from bezlab.motion.validate import check_clip

            for clip in self.clips:
                check_clip(clip, robot=robot, profile=profile)
        if not self.clips:
            raise ValueError("TransitionSampler needs at least one clip")
        if k < 1 or dt <= 0:
            raise ValueError(f"need k >= 1 and dt > 0, got k={k}, dt={dt}")
        self.dt, self.k, self.dtype, self.device = float(dt), int(k), dtype, torch.device(device)
        self.window = (self.k - 1) * self.dt
        self.spans = np.array([c.duration - self.window for c in self.clips])
        short = [c.name for c, s in zip(self.clips, self.spans) if s < 0]
        if short:
            raise ValueError(f"clips {short} are shorter than a window of {self.k} frames at dt={self.dt}")
        if weights is None:
            weights = np.maximum(self.spans, 1e-9)
        weights = np.asarray(weights, dtype=float)
        if weights.shape != (len(self.clips),) or (weights < 0).any() or weights.sum() <= 0:
            raise ValueError(f"weights must be {len(self.clips)} non-negative numbers, got {weights}")
        self.p = weights / weights.sum()
        self.rng = np.random.default_rng(seed)

    @classmethod
    def from_env(cls, env, clips, **kwargs) -> "TransitionSampler":
        """A sampler of `clips` at the control rate of `env` (a BezEnv), so that its windows are
        spaced like the policy's (s, s') pairs."""
        return cls(clips, dt=env.control_dt, **kwargs)

    @property
    def observation_dim(self) -> int:
        return self.k * AMP_OBS_DIM

    def sample_times(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        """Clip indices [n] and window start times [n]."""
        idx = self.rng.choice(len(self.clips), size=n, p=self.p)
        t0 = self.rng.random(n) * self.spans[idx]
        return idx, t0

    def windows(self, idx: np.ndarray, t0: np.ndarray, flatten: bool = True) -> torch.Tensor:
        """AMP features of the windows starting at t0 in clips idx."""
        n = len(idx)
        out = torch.empty(n, self.k, AMP_OBS_DIM, dtype=self.dtype)
        offsets = np.arange(self.k) * self.dt
        for c in np.unique(idx):
            rows = np.flatnonzero(idx == c)
            times = t0[rows, None] + offsets[None, :]
            out[rows] = self.clips[c].at(times).amp_observations(self.dtype)
        out = out.to(self.device)
        return out.reshape(n, -1) if flatten else out

    def sample(self, n: int, flatten: bool = True) -> torch.Tensor:
        idx, t0 = self.sample_times(n)
        return self.windows(idx, t0, flatten)

    def __call__(self, n: int) -> torch.Tensor:
        return self.sample(n)
