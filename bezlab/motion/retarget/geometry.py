"""Small numeric helpers of the retargeting pipeline: rotations, smoothing, run detection."""

from __future__ import annotations

import math

import mujoco
import numpy as np

from bezlab.motion.retarget import sources as S

def smoothstep(u):
    u = np.clip(u, 0.0, 1.0)
    return u ** 3 * (10 - 15 * u + 6 * u * u)


def gaussian_filter(x: np.ndarray, sigma: float) -> np.ndarray:
    """Zero-phase Gaussian low-pass along axis 0 (sigma in samples; edges held)."""
    x = np.asarray(x, dtype=float)
    if sigma <= 0.3 or len(x) < 3:
        return x.copy()
    r = int(math.ceil(3 * sigma))
    k = np.exp(-0.5 * (np.arange(-r, r + 1) / sigma) ** 2)
    k /= k.sum()
    pad = np.concatenate([np.repeat(x[:1], r, 0), x, np.repeat(x[-1:], r, 0)], 0)
    flat = pad.reshape(len(pad), -1)
    out = np.stack([np.convolve(flat[:, c], k, mode="valid") for c in range(flat.shape[1])], 1)
    return out.reshape(x.shape)


def rotvec_to_mat(v: np.ndarray) -> np.ndarray:
    v = np.atleast_2d(v)
    th = np.linalg.norm(v, axis=1)
    out = np.repeat(np.eye(3)[None], len(v), 0)
    for i in np.flatnonzero(th > 1e-12):
        k = v[i] / th[i]
        K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
        out[i] = np.eye(3) + math.sin(th[i]) * K + (1 - math.cos(th[i])) * K @ K
    return out


def mat_to_rotvec(R: np.ndarray) -> np.ndarray:
    R = np.atleast_3d(R).reshape(-1, 3, 3)
    out = np.zeros((len(R), 3))
    for i, M in enumerate(R):
        c = np.clip((np.trace(M) - 1) / 2, -1, 1)
        th = math.acos(c)
        w = np.array([M[2, 1] - M[1, 2], M[0, 2] - M[2, 0], M[1, 0] - M[0, 1]])
        if th < 1e-9:
            out[i] = w / 2
        elif th > math.pi - 1e-6:
            k = np.sqrt(np.maximum(np.diag(M) + 1, 0) / 2)
            k *= np.sign(w + 1e-30) if np.abs(w).max() > 1e-9 else 1.0
            out[i] = k * th
        else:
            out[i] = w * th / (2 * math.sin(th))
    return out


def mat_to_quat(R: np.ndarray) -> np.ndarray:
    q = np.zeros((len(R), 4))
    for i, M in enumerate(R):
        q[i] = np.zeros(4)
        mujoco.mju_mat2Quat(q[i], M.reshape(-1))
    return q


def rot_z(psi) -> np.ndarray:
    psi = np.atleast_1d(np.asarray(psi, dtype=float))
    return S.axis_rotation("z", psi)


def rot_y(phi) -> np.ndarray:
    phi = np.atleast_1d(np.asarray(phi, dtype=float))
    return S.axis_rotation("y", phi)


def hermite_correction(n: int, d0, d1) -> np.ndarray:
    """A quintic over n samples (index 0..n-1 maps to [0, 1]) from the boundary state d0 to d1,
    each (value, first, second derivative per sample), in arrays [..]."""
    if n <= 1:
        return np.asarray([d0[0]])
    T = n - 1
    s = np.arange(n, dtype=float)
    out = []
    p0, v0, a0 = (np.asarray(x, float) for x in d0)
    p1, v1, a1 = (np.asarray(x, float) for x in d1)
    d = p1 - p0
    c3 = (20 * d - (8 * v1 + 12 * v0) * T - (3 * a0 - a1) * T * T) / (2 * T ** 3)
    c4 = (-30 * d + (14 * v1 + 16 * v0) * T + (3 * a0 - 2 * a1) * T * T) / (2 * T ** 4)
    c5 = (12 * d - 6 * (v1 + v0) * T + (a1 - a0) * T * T) / (2 * T ** 5)
    sh = (n,) + (1,) * p0.ndim
    s = s.reshape(sh)
    out = p0 + v0 * s + a0 / 2 * s ** 2 + c3 * s ** 3 + c4 * s ** 4 + c5 * s ** 5
    return out


def runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """[(start, end_inclusive)] of the True runs of a boolean array."""
    m = np.concatenate([[False], np.asarray(mask, bool), [False]])
    d = np.diff(m.astype(int))
    return list(zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1) - 1))


def clean_runs(mask: np.ndarray, min_len: int) -> np.ndarray:
    """Fill False gaps and drop True runs shorter than min_len (gaps first; the clip ends are kept)."""
    m = np.asarray(mask, bool).copy()
    for a, b in runs(~m):
        if b - a + 1 < min_len and a > 0 and b < len(m) - 1:
            m[a:b + 1] = True
    for a, b in runs(m):
        if b - a + 1 < min_len:
            m[a:b + 1] = False
    return m


def boundary_state(x: np.ndarray, i: int, direction: int) -> tuple:
    """(value, velocity, acceleration) per sample of series x at index i, by one-sided differences
    into the side `direction` (-1: frames before i, +1: after)."""
    n = len(x)
    j1, j2 = i + direction, i + 2 * direction
    v = np.zeros_like(x[i])
    a = np.zeros_like(x[i])
    if 0 <= j1 < n:
        v = (x[i] - x[j1]) * (-direction)
        if 0 <= j2 < n:
            a = x[i] - 2 * x[j1] + x[j2]
    return x[i], v, a


def dilate(x: np.ndarray, width: int) -> np.ndarray:
    """A frame mask widened by `width` frames on each side (a sliding maximum)."""
    if width < 1:
        return x
    padded = np.pad(x, width, mode="edge")
    return np.max(np.lib.stride_tricks.sliding_window_view(padded, 2 * width + 1), axis=1)


def wrap_angle(a):
    """Angles into [-pi, pi)."""
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi
