"""What retargeting takes from each side: Bez's geometry (`bez_geometry`, from the MuJoCo model in
its ready pose) and the human clip's key points, contacts and angles (`analyse_human`, steps 1
and 2 of the `bezlab.motion.retarget.core` docstring); and how one pass samples the human clip at robot
frames (`robot_timeline`, `interp_frames`, `RetargetPass`)."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from bezlab.motion.kinematics import BezKinematics, bez_model
from bezlab.motion.retarget import sources as S
from bezlab.motion.retarget.geometry import clean_runs, mat_to_rotvec, rot_z, runs, wrap_angle
from bezlab.motion.retarget.ik import SIDES
from bezlab.motion.retarget.options import RetargetOptions
from bezlab.robot import constants as C


# ----------------------------------------------------------------------------- Bez geometry
@dataclass
class BezGeometry:
    leg_length: float          # hip joint to sole, straight leg
    hip_offset: np.ndarray     # hip centre in the torso frame
    hip_half_width: float
    hip_rest_height: float     # hip centre above the floor in the ready pose, feet flat
    foot_rest: dict            # side -> foot body relative to the hip centre, ready pose (x, y)
    foot_height: float         # foot body above the sole
    corners: dict              # side -> [4, 3] sole corners in the foot frame (fl, fr, bl, br)
    toe: dict                  # side -> toe line centre, foot frame
    heel: dict
    centre: dict
    max_reach: float           # hip joint to foot body


def bez_geometry(model=None) -> BezGeometry:
    m = model or bez_model()
    kin = BezKinematics(m)
    ready = np.array(C.ready_pose_vector())
    qpos = kin.qpos(np.zeros((1, 3)), np.array([[1.0, 0, 0, 0]]), ready[None])
    pos, _ = kin.body_poses(qpos)
    hip = {s: pos[m.body(f"{s}_hip_side").id][0] for s in SIDES}
    foot = {s: pos[m.body(f"{s}_foot").id][0] for s in SIDES}
    hip_c = (hip["left"] + hip["right"]) / 2
    corners = {s: np.array([m.site_pos[m.site(f"{s}_foot_{c}").id] for c in ("fl", "fr", "bl", "br")]) for s in SIDES}
    sole = -corners["left"][0, 2]
    thigh = float(np.linalg.norm(m.body_pos[m.body("left_calve").id]))
    shank = float(np.linalg.norm(m.body_pos[m.body("left_ankle").id]))
    return BezGeometry(
        leg_length=thigh + shank + sole, hip_offset=hip_c, hip_half_width=float(hip["left"][1] - hip_c[1]),
        hip_rest_height=float(hip_c[2] - foot["left"][2] + sole),
        foot_rest={s: (foot[s] - hip_c)[:2] for s in SIDES}, foot_height=float(sole), corners=corners,
        toe={s: corners[s][:2].mean(0) for s in SIDES}, heel={s: corners[s][2:].mean(0) for s in SIDES},
        centre={s: corners[s].mean(0) for s in SIDES}, max_reach=thigh + shank)


# ----------------------------------------------------------------------------- human analysis
@dataclass
class HumanAnalysis:
    """Everything taken from the human clip, per human frame (heading-normalised, z up)."""

    motion: S.HumanMotion
    fps: float
    points: dict
    floor: float
    leg_length: float
    hip_half_width: float
    rest: dict                 # point -> resting height
    trunk_yaw: np.ndarray      # [T]
    trunk_tilt: np.ndarray     # [T, 3] rotation vector of the trunk in its heading frame
    foot_yaw: dict             # side -> [T]
    foot_pitch: dict           # side -> [T] (relative to the flat foot; + heel up)
    foot_height: dict          # side -> [T] lowest foot point above its rest
    contact: dict              # side -> bool [T]
    toe_down: dict
    heel_down: dict
    arms: dict                 # joint name -> [T] (Bez conventions)
    head_pitch: np.ndarray


def _unwrap(a):
    return np.unwrap(np.asarray(a, dtype=float))


def _merge_pivots(contact: dict, foot_height: dict, lift: float) -> None:
    """Fill (in place) a foot's gap in contact that would make a flight (the other foot is off
    too) while that foot never rises `lift` m: it pivots or slides on the floor, it does not fly
    (a kick's stance foot turning on its ball at speed; as a flight it cost the kick its stance)."""
    for s, o in (SIDES, SIDES[::-1]):
        for a, b in runs(~contact[s]):
            if (~contact[o][a:b + 1]).any() and foot_height[s][a:b + 1].max() < lift:
                contact[s][a:b + 1] = True


def _despin_points(ha: HumanAnalysis) -> dict:
    """The human's key points with the turn of each foot in contact undone: a foot on the floor
    that pivots (a kick turning the body 145 deg on its stance foot) cannot be a flat lock, and
    a lock at one heading leaves the torso turned past Bez's hip-yaw range. Per frame the pose is
    turned back about the stance foot by the yaw that foot turned since the last frame (both feet
    in contact: their mean, about their midpoint), composed over the frames so that the correction
    is a continuous rigid motion; flights keep their turn (a ballistic body may spin)."""
    T = len(ha.trunk_yaw)
    R, t = np.eye(2), np.zeros(2)
    out = {k: v.copy() for k, v in ha.points.items()}
    for i in range(T):
        on = [s for s in SIDES if ha.contact[s][i] and i > 0 and ha.contact[s][i - 1]]
        if on:
            dpsi = float(np.mean([wrap_angle(ha.foot_yaw[s][i] - ha.foot_yaw[s][i - 1]) for s in on]))
            c = np.mean([(ha.points[f"{s}_ankle"][i, :2] + ha.points[f"{s}_toe"][i, :2]) / 2
                         if f"{s}_toe" in ha.points else ha.points[f"{s}_ankle"][i, :2] for s in on], axis=0)
            Rp = rot_z(-dpsi)[0][:2, :2]
            R, t = R @ Rp, -R @ Rp @ c + R @ c + t  # G <- G o (turn by -dpsi about c)
        for k, v in ha.points.items():
            out[k][i, :2] = R @ v[i, :2] + t
    return out


def analyse_human(h: S.HumanMotion, opts: RetargetOptions) -> HumanAnalysis:
    """Key points, contacts and angles of a human clip (turned to start at the origin facing +x),
    with the pivots of its feet in contact undone (`despin`)."""
    ha = _analyse(h, opts)
    if not opts.despin:
        return ha
    # the first frame is not moved, so the second analysis's normalisation leaves it in place
    return _analyse(replace(h, points=_despin_points(ha)), opts)


def _analyse(h: S.HumanMotion, opts: RetargetOptions) -> HumanAnalysis:
    """One analysis of the human clip (`analyse_human` without the despin)."""
    P = {k: v.copy() for k, v in h.points.items()}
    fps = h.fps
    hip_c = (P["left_hip"] + P["right_hip"]) / 2
    lat = P["left_hip"] - P["right_hip"]
    # heading of the first frame -> +x, first hip centre -> origin (horizontal)
    psi0 = math.atan2(-lat[0, 0], lat[0, 1])
    R0 = rot_z(-psi0)[0]
    o = np.array([hip_c[0, 0], hip_c[0, 1], 0.0])
    P = {k: (v - o) @ R0.T for k, v in P.items()}
    hip_c = (P["left_hip"] + P["right_hip"]) / 2

    # trunk frame: y across the hips, z from the hip centre to the neck, x = y cross z
    y = P["left_hip"] - P["right_hip"]
    y /= np.linalg.norm(y, axis=1, keepdims=True)
    up = P["neck"] - hip_c
    z = up - np.sum(up * y, axis=1, keepdims=True) * y
    z /= np.linalg.norm(z, axis=1, keepdims=True)
    x = np.cross(y, z)
    R_trunk = np.stack([x, y, z], axis=2)
    yaw = _unwrap(np.arctan2(x[:, 1], x[:, 0]))
    tilt = mat_to_rotvec(np.einsum("tji,tjk->tik", rot_z(yaw), R_trunk))

    # feet: sole points and their resting heights
    heel_key = {s: f"{s}_heel" if h.has(f"{s}_heel") else f"{s}_ankle" for s in SIDES}
    toe_key = {s: f"{s}_toe" if h.has(f"{s}_toe") else None for s in SIDES}
    rest = {}
    for k in list(P):
        rest[k] = float(np.percentile(P[k][:, 2], 5))
    toe_h = opts.toe_height if opts.toe_height is not None else float(h.meta.get("toe_height", 0.0))
    sole_pts = [rest[f"{s}_heel"] for s in SIDES if h.has(f"{s}_heel")]
    sole_pts += [rest[f"{s}_toe"] - toe_h for s in SIDES if toe_key[s]]
    floor = min(sole_pts) if sole_pts else min(rest[f"{s}_ankle"] for s in SIDES) - 0.08
    leg = np.mean([np.median(np.linalg.norm(P[f"{s}_hip"] - P[f"{s}_knee"], axis=1))
                   + np.median(np.linalg.norm(P[f"{s}_knee"] - P[f"{s}_ankle"], axis=1))
                   + rest[f"{s}_ankle"] - floor for s in SIDES])
    h_thr = opts.contact_height * leg
    v_thr = opts.contact_speed * leg

    def down(key):
        p = P[key]
        speed = np.linalg.norm(np.gradient(p, axis=0), axis=1) * fps
        return (p[:, 2] - rest[key] < h_thr) & (speed < v_thr)

    min_len = max(2, int(round(opts.min_phase * fps)))
    foot_yaw, foot_pitch, foot_height, contact, toe_down, heel_down = {}, {}, {}, {}, {}, {}
    for s in SIDES:
        back = P[heel_key[s]]
        front = P[toe_key[s]] if toe_key[s] else P[f"{s}_ankle"] + np.array([0.1, 0, -0.05])
        d = front - back
        foot_yaw[s] = _unwrap(np.arctan2(d[:, 1], d[:, 0]))
        pitch = np.arctan2(-d[:, 2], np.linalg.norm(d[:, :2], axis=1))  # + toes down / heel up
        hd = down(heel_key[s])
        td = down(toe_key[s]) if toe_key[s] else hd
        c = clean_runs(hd | td, min_len)
        flat = hd & td & c
        pitch0 = float(np.median(pitch[flat])) if flat.sum() >= 3 else float(np.median(pitch))
        foot_pitch[s] = pitch - pitch0
        hts = [P[heel_key[s]][:, 2] - rest[heel_key[s]]]
        if toe_key[s]:
            hts.append(P[toe_key[s]][:, 2] - rest[toe_key[s]])
        foot_height[s] = np.maximum(np.min(hts, axis=0), 0.0)
        contact[s], toe_down[s], heel_down[s] = c, td & c, hd & c
    _merge_pivots(contact, foot_height, opts.pivot_lift * leg)

    # arms: shoulder pitch in the trunk's sagittal plane (+ forward), elbow flexion
    arms = {}
    for s in SIDES:
        u = np.einsum("tji,tj->ti", R_trunk, P[f"{s}_elbow"] - P[f"{s}_shoulder"])
        f = np.einsum("tji,tj->ti", R_trunk, P[f"{s}_hand"] - P[f"{s}_elbow"])
        arms[f"{s}_arm_motor_0"] = _unwrap(np.arctan2(u[:, 0], -u[:, 2]))
        cosang = np.sum(u * f, 1) / (np.linalg.norm(u, axis=1) * np.linalg.norm(f, axis=1))
        arms[f"{s}_arm_motor_1"] = np.arccos(np.clip(cosang, -1, 1))
    if h.has("head"):
        v = np.einsum("tji,tj->ti", R_trunk, P["head"] - P["neck"])
        tiltf = np.arctan2(v[:, 0], v[:, 2])
        head_pitch = tiltf - np.median(tiltf)
    else:
        head_pitch = np.zeros(h.num_frames)
    hw = float(np.median(np.linalg.norm(P["left_hip"] - P["right_hip"], axis=1)) / 2)
    return HumanAnalysis(h, fps, P, floor, float(leg), hw, rest, yaw, tilt, foot_yaw, foot_pitch, foot_height,
                         contact, toe_down, heel_down, arms, head_pitch)


# ----------------------------------------------------------------------------- human time -> robot frames
def interp_frames(series: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Linear interpolation of a per-frame series [T, ...] at fractional frame indices x."""
    series = np.asarray(series, dtype=float)
    i0 = np.clip(np.floor(x).astype(int), 0, len(series) - 2)
    a = np.clip(x - i0, 0.0, 1.0).reshape((-1,) + (1,) * (series.ndim - 1))
    return series[i0] * (1 - a) + series[i0 + 1] * a


def robot_timeline(ha: HumanAnalysis, tscale: float, warp: np.ndarray, fps: float) -> np.ndarray:
    """Fractional human frame of each robot frame: robot time advances by tscale * warp[i] per
    human second around human frame i (warp >= 1 slows that part down)."""
    w = np.asarray(warp, dtype=float)
    dt_h = 1.0 / ha.fps
    r = np.concatenate([[0.0], np.cumsum(0.5 * (w[1:] + w[:-1]) * tscale * dt_h)])
    n = int(math.floor(r[-1] * fps + 1e-9)) + 1
    if n < 3:
        raise ValueError(f"the retargeted clip would have {n} frames; use a longer source")
    return np.interp(np.arange(n) / fps, r, np.arange(len(w), dtype=float))


@dataclass
class RetargetPass:
    """The scaling and timeline of one pass, shared by all its steps."""

    s: float            # length scale: Bez leg length / the human's
    Sc: float           # effective scale, amplitude * s
    Sh: float           # horizontal displacements (no gravity along them: any factor keeps flights ballistic)
    froude: float       # time scale sqrt(Sc)
    beta: float         # amplitude: the fraction of the human's angles kept
    x: np.ndarray       # fractional human frame of each robot frame
    n: int              # robot frames
    sig: float          # low-pass sigma, robot frames

    def pts(self, ha: HumanAnalysis, key: str) -> np.ndarray:
        return interp_frames(ha.points[key], self.x)

