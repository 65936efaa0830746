"""Human motion sources for retargeting: DeepMimic clips and BVH files -> key points over time.

Both readers produce a `HumanMotion`: world positions (metres, z up) of the same named key points
at a fixed frame rate: pelvis, hips, knees, ankles, toes (and heels where the source has them),
shoulders, elbows, hands, neck and head (`KEY_POINTS`). `bezlab.amp.retarget` maps those onto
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
import math
import re
from dataclasses import dataclass, field
from importlib.util import find_spec
from pathlib import Path

import numpy as np

from bezlab.amp.kinematics import quat_to_mat

# Key points of a HumanMotion. Optional ones (heels, toes, head) may be missing.
SIDES = ("left", "right")
LEG_POINTS = ("hip", "knee", "ankle", "toe", "heel")
ARM_POINTS = ("shoulder", "elbow", "hand")
KEY_POINTS: tuple[str, ...] = (("pelvis", "neck", "head")
                               + tuple(f"{s}_{p}" for s in SIDES for p in LEG_POINTS + ARM_POINTS))
REQUIRED_POINTS: tuple[str, ...] = ("pelvis", "neck") + tuple(
    f"{s}_{p}" for s in SIDES for p in ("hip", "knee", "ankle", "shoulder", "elbow", "hand"))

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
    with open(p) as fh:
        data = json.load(fh)
    return parse_deepmimic(data, name=p.stem.removeprefix("humanoid3d_"), source=str(p))


# ----------------------------------------------------------------------------- BVH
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
                         f"bezlab.amp.sources.BVH_NAMES lists the names it knows")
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
    return parse_bvh(p.read_text(), name=p.stem, source=str(p), scale=scale, up=up)


def read_source(path: str | Path, fmt: str | None = None, **kw) -> HumanMotion:
    """Read a human clip; `fmt` is "deepmimic" or "bvh" (default: from the suffix, .bvh -> bvh)."""
    fmt = fmt or ("bvh" if str(path).lower().endswith(".bvh") else "deepmimic")
    if fmt == "deepmimic":
        return read_deepmimic(path)
    if fmt == "bvh":
        return read_bvh(path, **kw)
    raise ValueError(f"unknown source format {fmt!r}; use 'deepmimic' or 'bvh'")
