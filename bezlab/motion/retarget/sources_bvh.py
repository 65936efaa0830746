"""BVH reader of `bezlab.motion.retarget.sources`: Biovision hierarchy text -> `HumanMotion`.

The format, the joint names it knows, units and axes are described in the `bezlab.motion.retarget.sources`
docstring, which covers both readers; `bezlab.motion.retarget.sources` re-exports everything public here.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from bezlab.motion.retarget.sources_motion import (REQUIRED_POINTS, SIDES, Y_UP_TO_Z_UP, HumanMotion, axis_rotation,
                                                   read_source_text)


@dataclass
class BvhJoint:
    name: str
    parent: int
    offset: np.ndarray
    channels: list[str]
    end_site: np.ndarray | None = None   # offset of an End Site child, if any


# Key point -> BVH joint names that may carry it (lower case, namespace dropped), best first.
BVH_NAMES: dict[str, tuple[str, ...]] = {
    "pelvis": ("hips", "hip", "pelvis", "root"),
    "neck": ("neck", "neck1", "spine3", "chest2"),
    "head": ("head",),
    **{f"{s}_{p}": tuple(n.format(S=S, s=s[0]) for n in names)
       for s, S in (("left", "Left"), ("right", "Right"))
       for p, names in {
           "hip": ("{S}UpLeg", "{S}Thigh", "{S}UpperLeg", "{S}Hip", "{s}thigh", "{s}femur"),
           "knee": ("{S}Leg", "{S}Shin", "{S}LowerLeg", "{S}Knee", "{s}shin", "{s}tibia"),
           "ankle": ("{S}Foot", "{S}Ankle", "{s}foot"),
           "toe": ("{S}ToeBase", "{S}Toe", "{S}Toes", "{s}toes", "{S}Toe_End"),
           "shoulder": ("{S}Arm", "{S}UpperArm", "{s}humerus", "{s}upperarm"),
           "elbow": ("{S}ForeArm", "{S}LowerArm", "{S}Elbow", "{s}radius", "{s}forearm"),
           "hand": ("{S}Hand", "{S}Wrist", "{s}hand", "{s}wrist"),
       }.items()},
}
_UNIT_CANDIDATES = (("m", 1.0), ("cm", 0.01), ("mm", 0.001), ("in", 0.0254), ("cmu", 0.0254 / 0.45))


def parse_bvh_text(text: str) -> tuple[list[BvhJoint], float, np.ndarray]:
    """(joints, frame time, channel values [T, C]) of BVH text."""
    tokens = text.split()
    i = 0
    joints: list[BvhJoint] = []
    stack: list[int] = []
    pending_end = False

    def expect(word):
        nonlocal i
        if i >= len(tokens) or tokens[i].upper() != word:
            got = tokens[i] if i < len(tokens) else "end of file"
            raise ValueError(f"BVH: expected {word!r}, got {got!r}")
        i += 1

    expect("HIERARCHY")
    while i < len(tokens):
        tok = tokens[i].upper()
        if tok in ("ROOT", "JOINT"):
            name = tokens[i + 1]
            i += 2
            expect("{")
            joints.append(BvhJoint(name, stack[-1] if stack else -1, np.zeros(3), []))
            stack.append(len(joints) - 1)
        elif tok == "END":
            i += 2  # End Site
            expect("{")
            pending_end = True
        elif tok == "OFFSET":
            v = np.array([float(x) for x in tokens[i + 1:i + 4]])
            i += 4
            if pending_end:
                joints[stack[-1]].end_site = v
            else:
                joints[stack[-1]].offset = v
        elif tok == "CHANNELS":
            n = int(tokens[i + 1])
            joints[stack[-1]].channels = [c.lower() for c in tokens[i + 2:i + 2 + n]]
            i += 2 + n
        elif tok == "}":
            i += 1
            if pending_end:
                pending_end = False
            else:
                stack.pop()
        elif tok == "MOTION":
            i += 1
            break
        else:
            raise ValueError(f"BVH: unexpected {tokens[i]!r} in the hierarchy")
    if not joints:
        raise ValueError("BVH: no joints")
    expect("FRAMES:")
    n_frames = int(tokens[i])
    i += 1
    expect("FRAME")
    expect("TIME:")
    frame_time = float(tokens[i])
    i += 1
    n_ch = sum(len(j.channels) for j in joints)
    values = np.array(tokens[i:i + n_frames * n_ch], dtype=float)
    if values.size != n_frames * n_ch:
        raise ValueError(f"BVH: {n_frames} frames of {n_ch} channels need {n_frames * n_ch} numbers, "
                         f"found {values.size}")
    if frame_time <= 0:
        raise ValueError(f"BVH: frame time must be > 0, got {frame_time}")
    return joints, frame_time, values.reshape(n_frames, n_ch)


def bvh_forward_kinematics(joints: list[BvhJoint], values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """World positions of every joint [T, J, 3] and of End Sites [T, J, 3] (NaN where none), in
    file units and axes."""
    T = len(values)
    pos = np.zeros((T, len(joints), 3))
    ends = np.full((T, len(joints), 3), np.nan)
    rot = [None] * len(joints)
    c = 0
    for j, jt in enumerate(joints):
        R = np.broadcast_to(np.eye(3), (T, 3, 3)).copy()
        trans = np.zeros((T, 3))
        for ch in jt.channels:
            v = values[:, c]
            c += 1
            if ch.endswith("rotation"):
                R = R @ axis_rotation(ch[0], np.radians(v))
            elif ch.endswith("position"):
                trans[:, "xyz".index(ch[0])] = v
            else:
                raise ValueError(f"BVH: unknown channel {ch!r} of joint {jt.name}")
        if jt.parent < 0:
            pos[:, j] = jt.offset + trans
            rot[j] = R
        else:
            Rp = rot[jt.parent]
            pos[:, j] = pos[:, jt.parent] + np.einsum("tij,tj->ti", Rp, jt.offset + trans)
            rot[j] = Rp @ R
        if jt.end_site is not None:
            ends[:, j] = pos[:, j] + rot[j] @ jt.end_site
    return pos, ends


def _bvh_lookup(joints: list[BvhJoint]) -> dict[str, int]:
    names = {}
    for j, jt in enumerate(joints):
        names.setdefault(jt.name.split(":")[-1].lower(), j)
    out = {}
    for key, cands in BVH_NAMES.items():
        for c in cands:
            if c.lower() in names:
                out[key] = names[c.lower()]
                break
    return out


def parse_bvh(text: str, name: str = "bvh", source: str = "", scale: float | None = None,
              up: str = "y") -> HumanMotion:
    """A HumanMotion from BVH text (see the module docstring for names, units and axes)."""
    joints, frame_time, values = parse_bvh_text(text)
    pos, ends = bvh_forward_kinematics(joints, values)
    idx = _bvh_lookup(joints)
    pts = {k: pos[:, j] for k, j in idx.items()}
    for s in SIDES:  # toes from the foot's End Site when the file has no toe joint
        a = idx.get(f"{s}_ankle")
        if f"{s}_toe" not in pts and a is not None and not np.isnan(ends[0, a, 0]):
            pts[f"{s}_toe"] = ends[:, a]
    if "neck" not in pts and "head" in pts:
        pts["neck"] = pts["head"]
    missing = [k for k in REQUIRED_POINTS if k not in pts]
    if missing:
        found = [jt.name for jt in joints]
        raise ValueError(f"{source or name}: BVH joints for {missing} not found (joints: {found}); "
                         f"bezlab.motion.retarget.sources.BVH_NAMES lists the names it knows")
    leg = np.median(np.linalg.norm(pts["left_hip"] - pts["left_knee"], axis=1)
                    + np.linalg.norm(pts["left_knee"] - pts["left_ankle"], axis=1))
    if scale is None:
        # hip-to-ankle length of an adult: 0.65 to 1.1 m; CMU's 0.45-inch unit before inches
        unit, scale = next(((u, f) for u, f in _UNIT_CANDIDATES if 0.6 <= leg * f <= 1.1),
                           ("guess", 0.85 / leg))
    else:
        unit = "given"
    if up == "y":
        A = Y_UP_TO_Z_UP
    elif up == "z":
        A = np.eye(3)
    else:
        raise ValueError(f"up must be 'y' or 'z', got {up!r}")
    pts = {k: (v * scale) @ A.T for k, v in pts.items()}
    return HumanMotion(1.0 / frame_time, pts, name=name, source=source,
                       meta={"format": "bvh", "unit": unit, "metres_per_unit": float(scale), "up": up,
                             "joints": {k: joints[j].name for k, j in idx.items()}})


def read_bvh(path: str | Path, scale: float | None = None, up: str = "y") -> HumanMotion:
    p = Path(path)
    text = read_source_text(p)
    try:
        return parse_bvh(text, name=p.stem, source=str(p), scale=scale, up=up)
    except ValueError as err:  # the parser's messages name the line, not the file
        raise ValueError(f"{p}: {err}") from None
