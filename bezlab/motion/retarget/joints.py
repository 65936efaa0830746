"""Joint-space continuity of a retargeted clip: the joint ranges, and IK solutions kept only when
they are continuous with their neighbours (no other IK branch, no flip across a range)."""

from __future__ import annotations

import numpy as np

from bezlab.robot import constants as C

MAX_LOCK_STEP = 0.3  # rad: a contact lock may move a joint this far from the previous frame
LOWER = np.array([C.JOINT_LIMITS[n][0] for n in C.JOINT_NAMES])
UPPER = np.array([C.JOINT_LIMITS[n][1] for n in C.JOINT_NAMES])
LEGS = np.array([k for k, n in enumerate(C.JOINT_NAMES) if "_leg_" in n])


def unwrap_towards(q: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """`q` with each angle moved by whole turns to the one nearest `ref` (a hinge is 2 pi periodic,
    and the leg IK's unbounded iterations may land any number of turns away)."""
    return q - 2 * np.pi * np.round((q - ref) / (2 * np.pi))


def continuous_solution(solved: np.ndarray, previous: np.ndarray, following: np.ndarray | None = None,
                        step: float = MAX_LOCK_STEP, cols=None) -> np.ndarray | None:
    """`solved` unwrapped towards `previous` if it is then inside the joint ranges and no joint moves
    more than `step` from `previous` (nor from `following`, the next frame where that one is kept);
    None otherwise (another IK branch, or a flip across a range). With `cols`, only those joints
    are judged (a leg solved alone: the other leg's low-passed angles, clamped later, past a
    limit rejected a kick's stance leg for eight frames, and its sole slid 0.1 m/s)."""
    q = unwrap_towards(solved, previous)
    c = slice(None) if cols is None else cols
    inside = np.all((q[c] >= LOWER[c] - 1e-6) & (q[c] <= UPPER[c] + 1e-6))
    near = [previous] + ([] if following is None else [following])
    return q if inside and all(np.abs(q[c] - r[c]).max() <= step for r in near) else None
