"""Quaternion formulas shared by numpy code (motion clips, kinematics) and torch code (the env,
AMP features): one implementation, for arrays or tensors alike. Quaternions are (w, x, y, z).

The env's hot path keeps its own batched form (`bezlab.envs.state.rotation_matrix`: one outer
product and one matmul), the same matrix computed in fewer torch ops.
"""

from __future__ import annotations

import numpy as np


def _lib(q):
    """numpy, or torch for a tensor (torch is only imported when a tensor is passed)."""
    if isinstance(q, np.ndarray):
        return np
    import torch

    return torch


def quat_to_mat(q):
    """Rotation matrices [..., 3, 3] of unit quaternions [..., 4] (numpy arrays or torch tensors)."""
    lib = _lib(q)
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    return lib.stack([
        lib.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
        lib.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
        lib.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
    ], -2)


def quat_multiply(a, b):
    """Hamilton products a * b [..., 4] of quaternions [..., 4] (numpy arrays or torch tensors)."""
    lib = _lib(a)
    w1, x1, y1, z1 = a[..., 0], a[..., 1], a[..., 2], a[..., 3]
    w2, x2, y2, z2 = b[..., 0], b[..., 1], b[..., 2], b[..., 3]
    return lib.stack([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                      w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2], -1)


def yaw_of(q):
    """Heading about the world z axis of the body x axis, for unit quaternions [..., 4]."""
    lib = _lib(q)
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    atan2 = np.arctan2 if lib is np else lib.atan2
    return atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
