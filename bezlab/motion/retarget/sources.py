"""Human motion sources for retargeting: DeepMimic clips and BVH files -> key points over time.

Both readers produce a `HumanMotion`: world positions (metres, z up) of the same named key points
at a fixed frame rate: pelvis, hips, knees, ankles, toes (and heels where the source has them),
shoulders, elbows, hands, neck and head (`KEY_POINTS`). `bezlab.motion.retarget.core` maps those onto
Bez; nothing here knows about the robot.

DeepMimic (`read_deepmimic`): the JSON motion files of DeepMimic, also shipped in the `pybullet`
wheel (`pybullet_data/data/motions/humanoid3d_*.txt`). `{"Loop": ..., "Frames": [[...], ...]}`,
each row 44 numbers, y up:
    [duration, root position xyz, root quat (w, x, y, z), chest quat, neck quat,
     right hip quat, right knee angle, right ankle quat, right shoulder quat, right elbow angle,
     left hip quat, left knee angle, left ankle quat, left shoulder quat, left elbow angle]
The quaternions are joint rotations relative to the parent link (the root's is in the world),
knee and elbow angles are about the link's local z axis. Key points come from forward kinematics
of the DeepMimic humanoid (`DEEPMIMIC_SKELETON`: pybullet_data/humanoid/humanoid.urdf's joint
origins times the 0.25 globalScaling with which pybullet's DeepMimic environment loads it).

BVH (`read_bvh`): the Biovision hierarchy text format as CMU (cgspeed conversion), SFU and most
mocap tools write it: a HIERARCHY of ROOT / JOINT / End Site blocks with OFFSET and CHANNELS, then
MOTION with Frames, Frame Time and one row of channel values per frame. Rotation channels compose
in the order listed (intrinsic: "Zrotation Xrotation Yrotation" is Rz @ Rx @ Ry), degrees.
Joint names are matched case-insensitively, namespace prefixes ("mixamorig:") dropped
(`BVH_NAMES`). Units are guessed from the leg length (m, cm, mm, inches, CMU's 0.45-inch
units) unless `scale` (metres per file unit) is given; the up axis is y unless `up="z"`.
"""

from __future__ import annotations

import json
import re
from importlib.util import find_spec
from pathlib import Path

import numpy as np

# The key points, `HumanMotion` and the BVH reader live in their own modules (the BVH reader needs
# `HumanMotion` too, and importing it from here would be circular); they are re-exported so that
# `bezlab.motion.retarget.sources` stays the one place to import any source from.
from bezlab.motion.retarget.sources_motion import (  # noqa: F401 (re-exported)
    ARM_POINTS, KEY_POINTS, LEG_POINTS, REQUIRED_POINTS, SIDES, SOURCE_FORMATS, Y_UP_TO_Z_UP, HumanMotion,
    axis_rotation, quat_to_matrix, read_source_text, resample_uniform)
from bezlab.motion.retarget.sources_bvh import (  # noqa: F401 (re-exported)
    BVH_NAMES, BvhJoint, bvh_forward_kinematics, parse_bvh, parse_bvh_text, read_bvh)


# ----------------------------------------------------------------------------- DeepMimic
# The DeepMimic humanoid (pybullet_data/humanoid/humanoid.urdf, loaded with globalScaling=0.25
# by pybullet's DeepMimic environment): each joint's origin in its parent link's frame, metres,
# y up, x forward, z to the right. Feet: the ankle link's collision box, centre (0.045, -0.0225, 0),
# full size (0.177, 0.055, 0.09), so the sole is 0.05 m below the ankle joint, the toe 0.1335 m
# ahead of it and the heel 0.0435 m behind. The head point is the centre of the neck link's
# collision sphere. `deepmimic_skeleton_from_urdf` reads the same figures from an installed
# pybullet_data (the tests compare them).
DEEPMIMIC_SCALE = 0.25
DEEPMIMIC_SKELETON: dict[str, tuple[float, float, float]] = {
    "chest": (0.0, 0.236151, 0.0),            # root -> chest joint
    "neck": (0.0, 0.223894, 0.0),             # chest -> neck joint
    "right_hip": (0.0, 0.0, 0.084887),        # root -> hip joints
    "left_hip": (0.0, 0.0, -0.084887),
    "knee": (0.0, -0.421546, 0.0),            # hip -> knee
    "ankle": (0.0, -0.40987, 0.0),            # knee -> ankle
    "right_shoulder": (-0.02405, 0.2435, 0.18311),  # chest -> shoulders
    "left_shoulder": (-0.02405, 0.2435, -0.18311),
    "elbow": (0.0, -0.274788, 0.0),           # shoulder -> elbow
    "wrist": (0.0, -0.258947, 0.0),           # elbow -> wrist (hand key point)
    "toe": (0.1335, -0.05, 0.0),              # ankle -> front of the sole
    "heel": (-0.0435, -0.05, 0.0),            # ankle -> back of the sole
    "head": (0.0, 0.175, 0.0),                # neck -> head centre
}
# Column layout of a frame row.
DEEPMIMIC_COLUMNS: dict[str, slice | int] = {
    "duration": 0, "root_pos": slice(1, 4), "root_rot": slice(4, 8), "chest": slice(8, 12),
    "neck": slice(12, 16), "right_hip": slice(16, 20), "right_knee": 20, "right_ankle": slice(21, 25),
    "right_shoulder": slice(25, 29), "right_elbow": 29, "left_hip": slice(30, 34), "left_knee": 34,
    "left_ankle": slice(35, 39), "left_shoulder": slice(39, 43), "left_elbow": 43,
}
DEEPMIMIC_ROW = 44


def pybullet_data_dir() -> Path | None:
    """The installed pybullet_data package folder (from the `pybullet` wheel), or None."""
    try:
        spec = find_spec("pybullet_data")
    except (ImportError, ValueError):
        return None
    if spec is None or not spec.submodule_search_locations:
        return None
    return Path(list(spec.submodule_search_locations)[0])


def deepmimic_motion_dir() -> Path | None:
    d = pybullet_data_dir()
    if d is None or not (d / "data" / "motions").is_dir():
        return None
    return d / "data" / "motions"


def list_deepmimic_clips() -> list[Path]:
    """The DeepMimic humanoid clips in the installed pybullet_data (empty without pybullet)."""
    d = deepmimic_motion_dir()
    return sorted(d.glob("humanoid3d_*.txt")) if d else []


def find_deepmimic_clip(name: str) -> Path:
    """A clip path from a path or a pybullet_data clip name ("humanoid3d_jump", "jump")."""
    p = Path(name)
    if p.exists():
        return p
    clips = list_deepmimic_clips()
    for c in clips:
        if name in (c.name, c.stem, c.stem.removeprefix("humanoid3d_")):
            return c
    where = (f"pybullet_data has {[c.stem for c in clips]}" if clips else
             "pybullet is not installed (pip install -e '.[retarget]'), so give a path to the clip file")
    raise FileNotFoundError(f"no DeepMimic clip {name!r}: not a file, and {where}")


def deepmimic_skeleton_from_urdf(path: str | Path | None = None, scale: float = DEEPMIMIC_SCALE) -> dict:
    """Joint origins of the DeepMimic humanoid URDF (pybullet_data/humanoid/humanoid.urdf by
    default), times `scale`, keyed as DEEPMIMIC_SKELETON (without the foot and head points)."""
    if path is None:
        d = pybullet_data_dir()
        if d is None:
            raise FileNotFoundError("pybullet_data is not installed")
        path = d / "humanoid" / "humanoid.urdf"
    text = Path(path).read_bytes().replace(b"\x00", b"").decode("utf-8", "replace")
    origins = {}
    for m in re.finditer(r'<joint\s+name\s*=\s*"(\w+)".*?</joint>', text, re.S):
        o = re.search(r'<origin[^>]*xyz\s*=\s*"([^"]+)"', m.group(0))
        if o:
            origins[m.group(1)] = tuple(scale * float(x) for x in o.group(1).split())
    return {"chest": origins["chest"], "neck": origins["neck"], "right_hip": origins["right_hip"],
            "left_hip": origins["left_hip"], "knee": origins["right_knee"], "ankle": origins["right_ankle"],
            "right_shoulder": origins["right_shoulder"], "left_shoulder": origins["left_shoulder"],
            "elbow": origins["right_elbow"], "wrist": origins["right_wrist"]}


def deepmimic_forward_kinematics(frames: np.ndarray, skeleton: dict | None = None) -> dict[str, np.ndarray]:
    """Key points [T, 3] in DeepMimic's own frame (y up) for frame rows [T, 44]."""
    sk = {k: np.asarray(v, float) for k, v in (skeleton or DEEPMIMIC_SKELETON).items()}
    f = np.asarray(frames, dtype=float)
    col = DEEPMIMIC_COLUMNS
    R = lambda name: quat_to_matrix(f[:, col[name]])  # noqa: E731
    apply = lambda Rm, v: np.einsum("tij,j->ti", Rm, v)  # noqa: E731
    root = f[:, col["root_pos"]]
    R_root = R("root_rot")
    chest = root + apply(R_root, sk["chest"])
    R_chest = R_root @ R("chest")
    neck = chest + apply(R_chest, sk["neck"])
    R_neck = R_chest @ R("neck")
    pts = {"pelvis": root, "chest": chest, "neck": neck, "head": neck + apply(R_neck, sk["head"])}
    for side in SIDES:
        hip = root + apply(R_root, sk[f"{side}_hip"])
        R_hip = R_root @ R(f"{side}_hip")
        knee = hip + apply(R_hip, sk["knee"])
        R_knee = R_hip @ axis_rotation("z", f[:, col[f"{side}_knee"]])
        ankle = knee + apply(R_knee, sk["ankle"])
        R_ankle = R_knee @ R(f"{side}_ankle")
        sh = chest + apply(R_chest, sk[f"{side}_shoulder"])
        R_sh = R_chest @ R(f"{side}_shoulder")
        elbow = sh + apply(R_sh, sk["elbow"])
        R_el = R_sh @ axis_rotation("z", f[:, col[f"{side}_elbow"]])
        pts.update({f"{side}_hip": hip, f"{side}_knee": knee, f"{side}_ankle": ankle,
                    f"{side}_toe": ankle + apply(R_ankle, sk["toe"]),
                    f"{side}_heel": ankle + apply(R_ankle, sk["heel"]),
                    f"{side}_shoulder": sh, f"{side}_elbow": elbow, f"{side}_hand": elbow + apply(R_el, sk["wrist"])})
    return pts


def parse_deepmimic(data: dict, name: str = "deepmimic", source: str = "", fps: float | None = None) -> HumanMotion:
    """A HumanMotion from a DeepMimic motion (the parsed JSON)."""
    if not isinstance(data, dict) or "Frames" not in data:
        raise ValueError(f"{source or name}: not a DeepMimic motion (no 'Frames')")
    frames = np.asarray(data["Frames"], dtype=float)
    if frames.ndim != 2 or frames.shape[1] != DEEPMIMIC_ROW:
        raise ValueError(f"{source or name}: DeepMimic humanoid frames must have {DEEPMIMIC_ROW} numbers "
                         f"each, got shape {frames.shape}")
    if len(frames) < 2:
        raise ValueError(f"{source or name}: needs at least 2 frames")
    dur = frames[:-1, 0]
    if (dur <= 0).any():
        raise ValueError(f"{source or name}: frame durations must be > 0")
    times = np.concatenate([[0.0], np.cumsum(dur)])
    pts = deepmimic_forward_kinematics(frames)
    pts.pop("chest")
    pts = {k: v @ Y_UP_TO_Z_UP.T for k, v in pts.items()}
    rate = fps or 1.0 / float(np.median(dur))
    if np.allclose(dur, 1.0 / rate, rtol=1e-4):
        rate = 1.0 / float(np.mean(dur))
    else:
        pts = resample_uniform(times, pts, rate)
    return HumanMotion(rate, pts, name=name, source=source,
                       meta={"format": "deepmimic", "loop": data.get("Loop"), "source_frames": len(frames)})


def read_deepmimic(path: str | Path) -> HumanMotion:
    """A DeepMimic clip file (path, or a clip name in the installed pybullet_data)."""
    p = find_deepmimic_clip(str(path))
    try:
        data = json.loads(read_source_text(p))
    except json.JSONDecodeError as err:
        raise ValueError(f"{p}: not a DeepMimic clip ({err}); bezlab-retarget reads {SOURCE_FORMATS}") from None
    return parse_deepmimic(data, name=p.stem.removeprefix("humanoid3d_"), source=str(p))


def read_source(path: str | Path, fmt: str | None = None, **kw) -> HumanMotion:
    """Read a human clip; `fmt` is "deepmimic" or "bvh" (default: from the suffix, .bvh -> bvh)."""
    fmt = fmt or ("bvh" if str(path).lower().endswith(".bvh") else "deepmimic")
    if fmt == "deepmimic":
        return read_deepmimic(path)
    if fmt == "bvh":
        return read_bvh(path, **kw)
    raise ValueError(f"unknown source format {fmt!r}; use 'deepmimic' or 'bvh'")
