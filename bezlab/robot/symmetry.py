"""Bez's left-right mirror: which joint, foot corner and vector component becomes which when the
robot is reflected through its sagittal (x-z) plane.

The URDF mirrors the right limbs in y and flips their yaw and roll axes, so a left joint angle
and the right joint angle of the mirrored pose are equal (sign +1); only the head's yaw axis
(one joint on the centre line, axis +z) changes sign. Vectors reflect as (x, -y, z); angular
velocities, being pseudovectors, as (-x, y, -z). Pure Python, so `bezlab.robot` stays light.
"""

from __future__ import annotations

from bezlab.robot.constants import FOOT_CORNER_SITES, JOINT_NAMES


def _other_side(name: str) -> str:
    for a, b in (("left_", "right_"), ("right_", "left_")):
        if name.startswith(a):
            return b + name[len(a):]
    return name


# mirrored[i] = sign[i] * original[INDEX[i]]
JOINT_MIRROR_INDEX: tuple[int, ...] = tuple(JOINT_NAMES.index(_other_side(n)) for n in JOINT_NAMES)
JOINT_MIRROR_SIGN: tuple[float, ...] = tuple(-1.0 if n == "head_motor_0" else 1.0 for n in JOINT_NAMES)

# A corner's mirror image is on the other foot and on the other side of it: front-left <-> front-right.
_CORNER = {"fl": "fr", "fr": "fl", "bl": "br", "br": "bl"}
FOOT_CORNER_MIRROR_INDEX: tuple[int, ...] = tuple(
    FOOT_CORNER_SITES.index(_other_side(s)[:-2] + _CORNER[s[-2:]]) for s in FOOT_CORNER_SITES)

VECTOR_SIGN = (1.0, -1.0, 1.0)         # positions, velocities, accelerations, gravity
PSEUDOVECTOR_SIGN = (-1.0, 1.0, -1.0)  # angular velocities
PLANAR_SIGN = (1.0, -1.0)              # floor-plane vectors (goal direction, ball position)

# Mirror rules by name: (index or None for identity, signs or None for +1). `joints` and `feet`
# permute, the vector rules flip signs, `none` leaves a value alone (scalars, physics factors).
RULES: dict[str, tuple[tuple[int, ...] | None, tuple[float, ...] | None]] = {
    "joints": (JOINT_MIRROR_INDEX, JOINT_MIRROR_SIGN),
    "feet": (FOOT_CORNER_MIRROR_INDEX, None),
    "vector": (None, VECTOR_SIGN),
    "pseudovector": (None, PSEUDOVECTOR_SIGN),
    "planar": (None, PLANAR_SIGN),
    "none": (None, None),
}


def mirror_columns(rules: list[tuple[str, int]]) -> tuple[list[int], list[float]]:
    """The (index, sign) of a vector made of blocks, each `(rule, size)`: the mirrored vector is
    `sign * v[index]`. A block's size must be its rule's (18 for joints, 3 for vectors...) or a
    whole multiple of it: a history of such values, each entry mirrored alike."""
    index, sign, start = [], [], 0
    for rule, size in rules:
        if rule not in RULES:
            raise ValueError(f"unknown mirror rule {rule!r}; rules: {sorted(RULES)}")
        perm, signs = RULES[rule]
        part = len(perm) if perm is not None else len(signs) if signs is not None else size
        if part == 0:  # an empty block of a rule of any size mirrors to nothing
            continue
        if size == 0 or size % part:
            raise ValueError(f"mirror rule {rule!r} is for {part} values (or a history of them), got a block of {size}")
        for _ in range(size // part):
            index += [start + (perm[i] if perm is not None else i) for i in range(part)]
            sign += list(signs) if signs is not None else [1.0] * part
            start += part
    return index, sign
