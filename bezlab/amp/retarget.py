"""Retarget human motion capture onto Bez: `bezlab-retarget <source> --format deepmimic|bvh --out clip.npz`.

The path from a human clip to a robot clip that `bezlab.amp.validate` accepts:

1. Read the clip (`bezlab.amp.sources`: DeepMimic JSON or BVH) into key points: pelvis, hips,
   knees, ankles, toes and heels, shoulders, elbows, hands, neck, head (metres, z up). Turn it
   so that it starts at the origin facing +x; estimate the floor and each foot point's resting
   height.
2. Contacts, on the human: a foot point (toe, heel) touches while it is within `contact_height`
   leg lengths of its resting height and slower than `contact_speed` leg lengths per second; a
   foot is in contact while its toe or its heel touches (runs shorter than `min_phase` merged).
3. Scale: s = Bez leg length (hip to sole, 0.1975 m) / the human's (hip-knee + knee-ankle +
   ankle height). Displacements of the body from its rest posture scale by S = amplitude * s:
   the hip centre (from Bez's ready-pose hip height), the feet (from Bez's ready stance);
   trunk tilt, foot pitch, arm and head angles move from Bez's rest by `amplitude` times the
   human's (the slow heading is kept; `horizontal` scales horizontal displacements further, which
   gravity does not mind). Time scales by the Froude rule, t_robot = t_human * sqrt(S),
   which keeps g: a ballistic flight stays ballistic (apex heights times S, flight times times
   sqrt(S)). `time_stretch` > 1 slows the whole clip further (only sensible without flight).
4. Robot targets per frame: torso pose (hip centre and trunk orientation), foot poses and arm and
   head joints (Bez's 2-DOF arms take the human shoulder pitch in the trunk's sagittal plane and
   the elbow flexion; the head its pitch). A foot in contact is locked: flat on the floor at one
   place and heading for the whole phase, pitching only about its toe line (heel raised) or its
   heel line (toes raised) by the human foot's pitch. A swinging foot moves from the lift-off
   pivot to the touch-down pivot: it first rises (at least `swing_clearance`), moves forward while
   clear of the floor, and pitches with the human's foot (joined smoothly, position, rate and
   acceleration, to the contact phases). Targets are low-passed (zero-phase Gaussian, `smooth` s).
5. Inverse kinematics per frame, warm-started from the previous one: mink (`mink.solve_ik` with
   FrameTasks for the torso and both feet, a PostureTask toward the ready pose and the joint-limit
   ConfigurationLimit, solver daqp) when it is installed (`pip install -e '.[retarget]'`),
   otherwise damped least squares on MuJoCo Jacobians (`mujoco.mj_jacBody`). Feet in contact are
   then polished onto their locks exactly by `bezlab.amp.ik.LegIK`.
6. Flight: while neither foot touches, the whole-body centre of mass is put on the least-squares
   parabola (acceleration exactly -g) through the retargeted one, the correction blending in and
   out over `flight_blend` s of the neighbouring contact phases (`LegIK.solve_com`, feet kept on
   their targets).
7. Limits: joints are clamped to their ranges; while a joint exceeds its servo's no-load speed
   (or the validator's acceleration bound) the clip is rebuilt (`max_rounds`, the best one kept):
   without flight, slower as a whole (`time_stretch`, uniform); with flight, smaller (`amplitude`,
   down to `min_amplitude`; joint speeds go about as sqrt(amplitude) at the Froude rate) and with a
   stronger low-pass near the flights, where time must keep the Froude rate (a slowed flight is
   no longer ballistic), while the parts more than `flight_window` s of human time away from a
   flight are slowed locally as needed.
8. A `MotionClip` (fps `fps`) checked by `validate_clip`; every problem is printed, and `--out` is
   written only if there are none (or with `--force`).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from bezlab.amp import sources as S
from bezlab.amp.clip import MotionClip
from bezlab.amp.ik import IKError, LegIK
from bezlab.amp.kinematics import BezKinematics, bez_model
from bezlab.amp.retarget_ik import SIDES, make_ik, mink_available  # noqa: F401 (mink_available: public)
from bezlab.amp.retarget_math import smoothstep, gaussian_filter, rotvec_to_mat, mat_to_rotvec, mat_to_quat, rot_z, rot_y, hermite_correction, runs, clean_runs, boundary_state
from bezlab.amp.validate import GRAVITY, Tolerances, servo_speed_limits, validate_clip
from bezlab.robot import constants as C



# ----------------------------------------------------------------------------- options
@dataclass
class RetargetOptions:
    fps: float = 120.0
    amplitude: float | None = None      # S / s; None: 1, reduced automatically for clips with flight
    horizontal: float | None = None     # extra factor on horizontal displacements; None: 1 (auto with flight)
    time_stretch: float | None = None   # extra slow-down; None: 1, raised automatically without flight
    auto_limits: bool = True            # rebuild slower / smaller until servo speed and acceleration fit
    speed_margin: float = 0.9           # aim at this fraction of the servo speed and acceleration bounds
    max_rounds: int = 8
    min_amplitude: float = 0.05         # the automatic amplitude goes no lower
    smooth: float = 0.015               # s (robot time): sigma of the zero-phase Gaussian low-pass
    max_smooth: float = 0.035           # s: the most the automatic rounds raise it to (near flights)
    contact_height: float = 0.03        # leg lengths above a point's resting height
    contact_speed: float = 0.5          # leg lengths per second
    min_phase: float = 0.05             # s (human time): shorter contact or swing runs are merged
    pitch_deadband: float = 0.05        # rad of human foot pitch ignored in contact (flat foot)
    swing_clearance: float = 0.008      # m: a swinging sole rises at least this high
    flight_clearance: float = 0.005     # m: the same in a flight (both feet off; the body rises too)
    hop_clearance: float = 0.0015       # m: the same for a foot landing where it took off
    snap: float = 0.002                 # m: a foot landing closer than this to its take-off lands there
    heading_smooth: float = 0.3         # s (human time): sigma of the heading kept at full scale
    swing_ramp: float = 0.3             # part of a swing spent lifting (and lowering) to the clearance
    flight_ramp: float = 0.5            # the same for a swing in a flight (short: a smooth bump)
    slip_clearance: float = 0.0045      # m: a sole lower than this moves only vertically (validator: 4 mm)
    flight_window: float = 0.15         # s (human time) around a flight kept at the Froude rate
    flight_blend: float = 0.06          # s of contact on each side of a flight to blend the COM in
    min_foot_distance: float = 0.075    # m between foot centres across the heading (feet 0.07 wide)
    ballistic: bool = True              # put the COM on a parabola in flights
    debug: bool = False
    backend: str = "auto"               # "mink", "dls" or "auto" (mink when installed)
    ik_iterations: int = 30
    toe_height: float | None = None     # m the toe point sits above the floor (None: from the source)
    start: float | None = None          # s of the human clip
    end: float | None = None


@dataclass
class Retargeted:
    clip: MotionClip
    problems: list
    info: dict = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return not self.problems


# ----------------------------------------------------------------------------- small maths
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


def analyse_human(h: S.HumanMotion, opts: RetargetOptions) -> HumanAnalysis:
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


# ----------------------------------------------------------------------------- IK backends
def _interp(series: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Linear interpolation of a per-frame series [T, ...] at fractional frame indices x."""
    series = np.asarray(series, dtype=float)
    i0 = np.clip(np.floor(x).astype(int), 0, len(series) - 2)
    a = np.clip(x - i0, 0.0, 1.0).reshape((-1,) + (1,) * (series.ndim - 1))
    return series[i0] * (1 - a) + series[i0 + 1] * a


def _deadband(x, w):
    return np.sign(x) * np.maximum(np.abs(x) - w, 0.0)


def _foot_pose(geo: BezGeometry, side: str, ref_world, ref_local, yaw, pitch):
    """Foot body position [N,3] and rotation [N,3,3] with the sole point ref_local (foot frame) at
    ref_world, heading yaw and pitch (+ heel up)."""
    R = rot_z(yaw) @ rot_y(pitch)
    pos = np.asarray(ref_world) - np.einsum("tij,tj->ti", R, np.broadcast_to(ref_local, (len(R), 3)))
    return pos, R


def _pivot_local(geo, side, pitch):
    """The sole line a foot pitched by `pitch` turns about: toe line (heel up), heel line."""
    p = np.where(np.asarray(pitch)[:, None] >= 0, geo.toe[side][None], geo.heel[side][None])
    return p


def _timeline(ha: HumanAnalysis, tscale: float, warp: np.ndarray, fps: float) -> np.ndarray:
    """Fractional human frame of each robot frame: robot time advances by tscale * warp[i] per
    human second around human frame i (warp >= 1 slows that part down)."""
    w = np.asarray(warp, dtype=float)
    dt_h = 1.0 / ha.fps
    r = np.concatenate([[0.0], np.cumsum(0.5 * (w[1:] + w[:-1]) * tscale * dt_h)])
    n = int(math.floor(r[-1] * fps + 1e-9)) + 1
    if n < 3:
        raise ValueError(f"the retargeted clip would have {n} frames; use a longer source")
    return np.interp(np.arange(n) / fps, r, np.arange(len(w), dtype=float))


def _build(ha: HumanAnalysis, geo: BezGeometry, ik, opts: RetargetOptions, amplitude: float,
           warp: np.ndarray, name: str, horizontal: float = 1.0) -> tuple[MotionClip, dict]:
    s = geo.leg_length / ha.leg_length
    Sc = amplitude * s
    Sh = horizontal * Sc  # horizontal displacements (no gravity along them: any factor keeps flights ballistic)
    froude = math.sqrt(Sc)
    T_h = (len(ha.trunk_yaw) - 1) / ha.fps
    fps = opts.fps
    x = _timeline(ha, froude, warp, fps)
    n = len(x)
    sig = opts.smooth * fps
    beta = amplitude
    P = ha.points

    def pts(key):
        return _interp(P[key], x)

    # ---- torso
    hip_h = (pts("left_hip") + pts("right_hip")) / 2
    hip_r = np.zeros((n, 3))
    hip_r[:, :2] = Sh * hip_h[:, :2]
    hip_r[:, 2] = geo.hip_rest_height + Sc * (hip_h[:, 2] - ha.floor - ha.leg_length)
    # headings: the slow heading of the trunk kept, deviations from it scaled like other angles
    heading_h = gaussian_filter(ha.trunk_yaw, opts.heading_smooth * ha.fps)
    heading = _interp(heading_h, x)
    yaw = gaussian_filter(heading + beta * (_interp(ha.trunk_yaw, x) - heading), sig)
    tilt = gaussian_filter(beta * _interp(ha.trunk_tilt, x), sig)
    R_torso = rot_z(yaw) @ rotvec_to_mat(tilt)
    hip_r = gaussian_filter(hip_r, sig)

    # ---- feet: the mapped ankles, kept apart across the heading
    contact = {sd: _interp(ha.contact[sd].astype(float), x) > 0.5 for sd in SIDES}
    fyaws, mappeds = {}, {}
    for sd in SIDES:
        sign = 1.0 if sd == "left" else -1.0
        fyaws[sd] = gaussian_filter(heading + beta * (_interp(ha.foot_yaw[sd], x) - heading), sig)
        ank = pts(f"{sd}_ankle")
        corr = np.stack([np.full(n, geo.foot_rest[sd][0]), np.full(n, geo.foot_rest[sd][1] - sign * Sh * ha.hip_half_width),
                         np.zeros(n)], 1)
        mp = np.zeros((n, 3))
        mp[:, :2] = Sh * ank[:, :2] + np.einsum("tij,tj->ti", rot_z(fyaws[sd]), corr)[:, :2]
        mp[:, 2] = geo.foot_height + Sc * (ank[:, 2] - ha.rest[f"{sd}_ankle"])
        mappeds[sd] = mp
    lat = np.stack([-np.sin(yaw), np.cos(yaw)], 1)
    sep = np.sum((mappeds["left"][:, :2] - mappeds["right"][:, :2]) * lat, 1)
    short = gaussian_filter(np.maximum(opts.min_foot_distance - sep, 0.0), sig)
    for sd, sign in (("left", 1.0), ("right", -1.0)):
        mappeds[sd][:, :2] += (sign * 0.5 * short)[:, None] * lat
    feet_pos, feet_R, phases = {}, {}, {}
    airborne = ~(contact["left"] | contact["right"])
    for sd in SIDES:
        fyaw, mapped = fyaws[sd], mappeds[sd]
        fpitch_raw = beta * _interp(ha.foot_pitch[sd], x)
        lift_all = Sc * gaussian_filter(_interp(ha.foot_height[sd], x), sig)
        c = contact[sd]
        pitch = gaussian_filter(_deadband(fpitch_raw, beta * opts.pitch_deadband), sig)
        pos = np.zeros((n, 3))
        R = np.zeros((n, 3, 3))
        ref_of = {}
        # contact phases: one flat lock (x, y, yaw) each, pitching about the toe or heel line
        cruns = runs(c)
        locks = []
        for a, b in cruns:
            idx = np.arange(a, b + 1)
            psi = float(np.median(fyaw[idx]))
            piv = _pivot_local(geo, sd, pitch[idx])
            disp = np.einsum("tij,tj->ti", rot_z(np.full(len(idx), psi)),
                             piv - np.einsum("tij,tj->ti", rot_y(pitch[idx]), piv))
            locks.append([np.median(mapped[idx, :2] - disp[:, :2], axis=0), psi])
        # a step shorter than `snap` is no step: the foot comes down where it took off
        still = set()
        for k in range(1, len(locks)):
            if (np.linalg.norm(locks[k][0] - locks[k - 1][0]) < opts.snap
                    and abs(locks[k][1] - locks[k - 1][1]) < opts.snap / 0.05):
                locks[k] = [locks[k - 1][0].copy(), locks[k - 1][1]]
                still.add(int(cruns[k][0]))
        for (a, b), (lxy, psi) in zip(cruns, locks):
            idx = np.arange(a, b + 1)
            yaws = np.full(len(idx), psi)
            piv = _pivot_local(geo, sd, pitch[idx])
            lock = np.array([lxy[0], lxy[1], geo.foot_height])
            piv_world = lock + np.einsum("tij,tj->ti", rot_z(yaws), piv)
            piv_world[:, 2] = 0.0
            p_, R_ = _foot_pose(geo, sd, piv_world, piv, yaws, pitch[idx])
            pos[idx], R[idx] = p_, R_
            ref_of[a] = (piv_world[0], piv[0], psi)
            ref_of[b] = (piv_world[-1], piv[-1], psi)
        # swing phases: from the lift-off pivot to the touch-down pivot
        for a, b in runs(~c):
            idx = np.arange(a, b + 1)
            prev = a - 1 if a > 0 else None
            nxt = b + 1 if b < n - 1 else None
            pt = pitch[idx]
            human_lift = lift_all[idx]
            in_flight = bool(airborne[idx].any())
            ramp = opts.flight_ramp if in_flight else opts.swing_ramp
            clear_min = opts.flight_clearance if in_flight else opts.swing_clearance
            if nxt is not None and nxt in still:
                # not moving across the floor: no need to clear the slip threshold (in a flight, just
                # clear of the floor, so that the flight shows)
                clear_min = opts.hop_clearance if in_flight else 0.0

            def gate(u, lift, two_sided):
                """Progress 0 -> 1 across the floor, only while the sole is clear of it."""
                free = np.flatnonzero(lift >= opts.slip_clearance)
                if len(free) >= 2:
                    u0, u1 = u[free[0]], u[free[-1]]
                    if not two_sided:
                        u1 = 1.0
                    return smoothstep((u - u0) / max(u1 - u0, 1e-6))
                g = 0.6 * ramp
                return smoothstep((u - g) / max((1 - 2 * g) if two_sided else (1 - g), 1e-6))

            if prev is not None and nxt is not None:
                (A, A_loc, psiA), (B, B_loc, psiB) = ref_of[prev], ref_of[nxt]
                u = (idx - prev) / (nxt - prev)
                env = smoothstep(u / ramp) * smoothstep((1 - u) / ramp)
                env_h = smoothstep(u / 0.15) * smoothstep((1 - u) / 0.15)  # the human's lift, joined at the ends
                lift = np.maximum(env_h * human_lift, env * clear_min)
                q = gate(u, lift, True)
                ref_xy = A[:2] + np.outer(q, B[:2] - A[:2])
                ref_loc = A_loc + np.outer(q, B_loc - A_loc)
                yw = psiA + (psiB - psiA) * q
            else:
                # a swing at an end of the clip: the mapped foot, joined to the neighbouring lock
                ref_loc = np.broadcast_to(geo.centre[sd], (len(idx), 3)).copy()
                yw = fyaw[idx].copy()
                off, _ = _foot_pose(geo, sd, np.zeros((len(idx), 3)), ref_loc, yw, pt)
                ref_xy = mapped[idx, :2] - off[:, :2]
                lift = np.maximum(human_lift, clear_min)
                j = nxt if nxt is not None else prev
                if j is not None:
                    B, B_loc, psiB = ref_of[j]
                    u = np.abs(idx - j) / (len(idx) + 1)        # 0 at the lock
                    lift = smoothstep(u / ramp) * lift
                    q = gate(u, lift, False)
                    ref_loc = B_loc + q[:, None] * (ref_loc - B_loc)
                    ref_xy = B[:2] + q[:, None] * (ref_xy - B[:2])
                    yw = psiB + q * (yw - psiB)
            # place the pivot so that the lowest sole corner is at `lift`
            Rw = rot_z(yw) @ rot_y(pt)
            cz = np.einsum("tij,cj->tci", Rw, geo.corners[sd])[..., 2]
            refz = np.einsum("tij,tj->ti", Rw, ref_loc)[:, 2]
            ref_w = np.concatenate([ref_xy, (lift - (cz.min(axis=1) - refz))[:, None]], axis=1)
            p_, R_ = _foot_pose(geo, sd, ref_w, ref_loc, yw, pt)
            pos[idx], R[idx] = p_, R_
        feet_pos[sd], feet_R[sd] = pos, R
        phases[sd] = [(int(a), int(b)) for a, b in cruns]

    # ---- torso pose from the hip centre; lowered where a leg could not reach its foot
    torso_pos = hip_r - np.einsum("tij,j->ti", R_torso, geo.hip_offset)
    drop = np.zeros(n)
    reach = 0.97 * geo.max_reach
    for sd, sign in (("left", 1.0), ("right", -1.0)):
        hip_j = torso_pos + np.einsum("tij,j->ti", R_torso, geo.hip_offset + np.array([0, sign * geo.hip_half_width, 0]))
        dvec = feet_pos[sd] - hip_j
        horiz = np.sum(dvec[:, :2] ** 2, 1)
        need = np.sqrt(np.maximum(reach ** 2 - horiz, 0.0))
        drop = np.maximum(drop, np.maximum(-dvec[:, 2] - need, 0.0))
    if drop.any():
        width = max(1, int(round(2 * sig)))
        padded = np.pad(drop, width, mode="edge")
        dil = np.max(np.lib.stride_tricks.sliding_window_view(padded, 2 * width + 1), axis=1)
        drop = gaussian_filter(dil, sig)
        torso_pos[:, 2] -= drop  # the legs are too short: bend the knees (lower the torso)
    torso_quat = mat_to_quat(R_torso)
    feet_quat = {sd: mat_to_quat(feet_R[sd]) for sd in SIDES}

    # ---- arms and head (joint space)
    ready = np.array(C.ready_pose_vector())
    joints_direct = {}
    for jn, series in ha.arms.items():
        v = (1 - beta) * ready[C.JOINT_NAMES.index(jn)] + beta * _interp(series, x)
        joints_direct[jn] = gaussian_filter(v, sig)
    joints_direct["head_motor_1"] = gaussian_filter(beta * _interp(ha.head_pitch, x), sig)
    joints_direct["head_motor_0"] = np.zeros(n)
    for jn in joints_direct:
        lo, hi = C.JOINT_LIMITS[jn]
        joints_direct[jn] = np.clip(joints_direct[jn], lo, hi)

    # ---- inverse kinematics, frame by frame
    m = ik.model
    kin = BezKinematics(m)
    qposadr = kin.joint_qpos
    root = kin.root_qpos
    posture = m.qpos0.copy()
    posture[qposadr] = ready
    q = posture.copy()
    q[root:root + 3] = torso_pos[0]
    q[root + 3:root + 7] = torso_quat[0]
    Q = np.zeros((n, m.nq))
    for i in range(n):
        feet_t = {sd: (feet_pos[sd][i], feet_quat[sd][i]) for sd in SIDES}
        for jn, v in joints_direct.items():
            q[qposadr[C.JOINT_NAMES.index(jn)]] = v[i]
            posture[qposadr[C.JOINT_NAMES.index(jn)]] = v[i]
        q = ik.solve(q, torso_pos[i], torso_quat[i], feet_t, posture)
        Q[i] = q
    root_pos = Q[:, root:root + 3].copy()
    root_quat = Q[:, root + 3:root + 7].copy()
    joints = Q[:, qposadr].copy()

    # ---- exact locks for feet in contact (the project's leg IK), with the solved torso pose
    leg = LegIK(bez_model())
    for i in range(n):
        locked = {sd: (feet_pos[sd][i], feet_quat[sd][i]) for sd in SIDES if contact[sd][i]}
        if locked:
            try:
                joints[i] = leg.solve(root_pos[i], root_quat[i], joints[i], locked, tol=1e-10)
            except IKError:
                pass

    # ---- flight: the centre of mass on a ballistic parabola
    flight = ~(contact["left"] | contact["right"])
    flights = []
    clipk = BezKinematics(bez_model())
    for a, b in runs(flight):
        if not opts.ballistic or a == 0 or b == n - 1 or b - a < 2:
            continue
        qp = clipk.qpos(root_pos, root_quat, joints)
        com = clipk.com(qp)
        idx = np.arange(a - 1, b + 2)  # the last contact frame to the first one
        tau = (idx - idx[0]) / fps
        A = np.stack([np.ones_like(tau), tau], 1)
        par = np.zeros((len(idx), 3))
        for ax in range(3):
            target = com[idx, ax] + (0.5 * GRAVITY * tau ** 2 if ax == 2 else 0.0)
            coef, *_ = np.linalg.lstsq(A, target, rcond=None)
            par[:, ax] = A @ coef - (0.5 * GRAVITY * tau ** 2 if ax == 2 else 0.0)
        e = par - com[idx]
        targets = {int(i): com[i] + e[k] for k, i in enumerate(idx)}
        nb = max(3, int(round(opts.flight_blend * fps)))
        for side_dir, edge in ((-1, 0), (+1, len(idx) - 1)):
            i_edge = int(idx[edge])
            e0 = boundary_state(e, edge, -side_dir)
            span = [i_edge + side_dir * k for k in range(1, nb + 1) if 0 <= i_edge + side_dir * k < n]
            if not span:
                continue
            # from the edge's (e, e', e'') to 0 over the blend (per frame derivatives)
            v0 = e0[1] * side_dir
            a0 = e0[2]
            corr = hermite_correction(len(span) + 1, (e0[0], v0, a0), (np.zeros(3), np.zeros(3), np.zeros(3)))
            for k, i in enumerate(span):
                targets[i] = com[i] + corr[k + 1]
        for i in sorted(targets):
            feet_t = {sd: (feet_pos[sd][i], feet_quat[sd][i]) for sd in SIDES}
            try:
                root_pos[i], joints[i] = leg.solve_com(targets[i], root_quat[i], joints[i], root_pos[i], feet_t,
                                                       axes=(0, 1, 2), tol=1e-10)
            except IKError:
                pass
        T_f = (b + 1 - (a - 1)) / fps
        vz = float((par[1, 2] - par[0, 2]) * fps + 0.5 * GRAVITY / fps)
        flights.append({"start_s": round((a - 1) / fps, 4), "end_s": round((b + 1) / fps, 4),
                        "duration_s": round(T_f, 4), "takeoff_vz": round(vz, 4),
                        "apex_above_takeoff_m": round(float(par[:, 2].max() - par[0, 2]), 5),
                        "distance_m": round(float(np.linalg.norm(par[-1, :2] - par[0, :2])), 5)})

    # ---- limits
    for k, jn in enumerate(C.JOINT_NAMES):
        lo, hi = C.JOINT_LIMITS[jn]
        joints[:, k] = np.clip(joints[:, k], lo, hi)
    meta = {"generator": "bezlab.amp.retarget", "source": ha.motion.source, "source_format": ha.motion.meta.get("format"),
            "ik_backend": ik.name, "human_leg_length_m": round(ha.leg_length, 5), "bez_leg_length_m": round(geo.leg_length, 5),
            "length_scale": s, "amplitude": amplitude, "horizontal": horizontal, "effective_scale": Sc,
            "froude_time_scale": froude,
            "time_stretch": float(np.max(warp)), "time_stretch_min": float(np.min(warp)),
            "time_scale": froude * float(np.max(warp)), "human_duration_s": T_h,
            "contact_phases": {sd: [[a / fps, b / fps] for a, b in phases[sd]] for sd in SIDES},
            "flights": flights}
    clip = MotionClip(fps, root_pos, root_quat, joints, name=name, meta=meta)
    if opts.debug:
        meta["_targets"] = {"torso_pos": torso_pos, "torso_quat": torso_quat, "feet_pos": feet_pos,
                            "feet_quat": feet_quat, "contact": contact, "x": x}
    return clip, meta


def _frame_ratios(clip: MotionClip, tol: Tolerances) -> tuple[np.ndarray, np.ndarray]:
    """Per frame: the largest joint speed over its servo limit, and acceleration over the bound."""
    lim = servo_speed_limits(tol.speed_margin)
    q = clip.joint_pos
    mean_v = np.abs(np.diff(q, axis=0)) * clip.fps
    v = np.maximum(np.abs(clip.joint_vel), np.maximum(np.pad(mean_v, ((0, 1), (0, 0))), np.pad(mean_v, ((1, 0), (0, 0)))))
    acc = np.zeros_like(q)
    if len(q) > 2:
        acc[1:-1] = np.abs(np.diff(q, n=2, axis=0)) * clip.fps ** 2
    return (v / lim).max(axis=1), acc.max(axis=1) / tol.max_joint_acc


def _dilate(x: np.ndarray, width: int) -> np.ndarray:
    if width < 1:
        return x
    padded = np.pad(x, width, mode="edge")
    return np.max(np.lib.stride_tricks.sliding_window_view(padded, 2 * width + 1), axis=1)


def flight_frames(ha: HumanAnalysis) -> np.ndarray:
    """Human frames in a flight (neither foot touches, not at the clip's ends)."""
    air = ~(ha.contact["left"] | ha.contact["right"])
    out = np.zeros_like(air)
    for a, b in runs(air):
        if a > 0 and b < len(air) - 1:
            out[a:b + 1] = True
    return out


def retarget(human: S.HumanMotion, options: RetargetOptions | None = None, name: str | None = None,
             verbose: bool = False, **overrides) -> Retargeted:
    """Retarget a HumanMotion onto Bez (see the module docstring); returns the clip, the
    validator's problems and facts about the scaling, contacts and flights."""
    opts = options or RetargetOptions()
    if overrides:
        opts = replace(opts, **overrides)
    if opts.start is not None or opts.end is not None:
        human = human.trim(opts.start, opts.end)
    ha = analyse_human(human, opts)
    geo = bez_geometry()
    ik = make_ik(bez_model(), opts.backend, opts.ik_iterations)
    T = len(ha.trunk_yaw)
    fl = flight_frames(ha)
    has_flight = bool(fl.any())
    # frames kept at the Froude rate: each flight and `flight_window` s of contact around it
    dist = np.full(T, np.inf)
    if has_flight:
        idx = np.flatnonzero(fl)
        dist = np.min(np.abs(np.arange(T)[:, None] - idx[None, :]), axis=1) / ha.fps
    lock_w = np.clip(dist / opts.flight_window - 1.0, 0.0, 1.0)  # 0 inside the window, 1 a window further
    lock_w = smoothstep(lock_w)
    amp = 1.0 if opts.amplitude is None else float(opts.amplitude)
    stretch0 = 1.0 if opts.time_stretch is None else float(opts.time_stretch)
    warp = np.full(T, stretch0)
    tol = Tolerances()
    name = name or human.name
    history = []
    m = opts.speed_margin
    best = None
    bopts = opts
    for rnd in range(opts.max_rounds):
        clip, meta = _build(ha, geo, ik, bopts, amp, warp, name, 1.0 if opts.horizontal is None else opts.horizontal)
        rv, ra = _frame_ratios(clip, tol)
        score = max(float(rv.max()), float(ra.max()))
        if best is None or score < best[0] - 1e-9:
            best = (score, clip, meta)
        x = _timeline(ha, math.sqrt(amp * geo.leg_length / ha.leg_length), warp, opts.fps)
        locked = lock_w[np.clip(np.round(x).astype(int), 0, T - 1)] < 1e-6 if has_flight else np.zeros(len(x), bool)
        history.append({"amplitude": round(amp, 5), "smooth_s": round(bopts.smooth, 4),
                        "time_stretch_max": round(float(warp.max()), 4),
                        "duration_s": round(clip.duration, 4), "speed_ratio": round(float(rv.max()), 4),
                        "acc_ratio": round(float(ra.max()), 4)})
        if verbose:
            print(f"  round {rnd}: amplitude {amp:.4f}, time stretch up to {warp.max():.3f}, {clip.duration:.3f} s: "
                  f"max speed {rv.max():.2f} of the servo limit, max acceleration {ra.max():.2f} of the bound",
                  file=sys.stderr)
        if not opts.auto_limits or score <= 1.0:
            break
        changed = False
        if has_flight and opts.amplitude is None and locked.any() and amp > opts.min_amplitude:
            rvl = float(rv[locked].max())
            if rvl > 1.0:
                # joint speeds scale about as sqrt(amplitude) at the Froude rate (accelerations
                # hardly change with it: those the low-pass has to handle)
                amp = max(opts.min_amplitude, amp * float(np.clip((m / rvl) ** 2, 0.5, 0.95)))
                changed = True
            ral = float(ra[locked].max())
            if ral > 1.0 and bopts.smooth < opts.max_smooth:
                # accelerations near a flight: low-pass harder (slowing down is not allowed there)
                bopts = replace(bopts, smooth=min(opts.max_smooth, bopts.smooth * max(1.15, math.sqrt(ral / m))))
                changed = True
        if opts.time_stretch is None:
            need = np.maximum(1.0, np.maximum(rv / m, np.sqrt(ra / m)))
            if has_flight:
                need = np.where(locked, 1.0, need)
            if need.max() > 1.0:
                # back onto human frames, widened and smoothed, then kept at 1 near flights
                hk = np.ones(T)
                np.maximum.at(hk, np.clip(np.round(x).astype(int), 0, T - 1), need)
                hk = gaussian_filter(_dilate(hk, int(round(0.05 * ha.fps))), 0.03 * ha.fps)
                if not has_flight:
                    hk = np.full(T, hk.max())
                warp = warp * (1.0 + (np.maximum(hk, 1.0) * 1.03 - 1.0) * (lock_w if has_flight else 1.0))
                changed = True
        if not changed:
            break
    _, clip, meta = best
    problems = validate_clip(clip)
    info = dict(meta)
    info["rounds"] = history
    info["human"] = {"name": human.name, "fps": human.fps, "frames": human.num_frames,
                     "duration_s": human.duration, "floor_m": ha.floor, **{k: v for k, v in human.meta.items()
                                                                          if isinstance(v, (str, int, float, type(None)))}}
    clip.meta.update({"rounds": history})
    return Retargeted(clip, problems, info)


# ----------------------------------------------------------------------------- CLI
def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="bezlab-retarget", description=__doc__.splitlines()[0])
    ap.add_argument("source", nargs="?", help="a clip file, or a DeepMimic clip name in pybullet_data (humanoid3d_jump)")
    ap.add_argument("--format", choices=("deepmimic", "bvh"), default=None, help="default: from the suffix")
    ap.add_argument("--out", type=Path, default=None, help="write the clip (.npz) if it passes the validator")
    ap.add_argument("--force", action="store_true", help="write --out even if the validator complains")
    ap.add_argument("--list", action="store_true", help="list the DeepMimic clips of the installed pybullet_data")
    ap.add_argument("--fps", type=float, default=120.0)
    ap.add_argument("--start", type=float, default=None, help="s of the source clip")
    ap.add_argument("--end", type=float, default=None, help="s of the source clip")
    ap.add_argument("--name", default=None)
    ap.add_argument("--amplitude", type=float, default=None, help="fraction of the leg-length scaling kept (default: auto)")
    ap.add_argument("--time-stretch", type=float, default=None, help="slow down beyond Froude (default: auto)")
    ap.add_argument("--no-auto", action="store_true", help="do not rebuild slower/smaller for servo limits")
    ap.add_argument("--backend", choices=("auto", "mink", "dls"), default="auto")
    ap.add_argument("--smooth", type=float, default=RetargetOptions.smooth, help="s, low-pass sigma")
    ap.add_argument("--bvh-scale", type=float, default=None, help="metres per BVH unit (default: guessed)")
    ap.add_argument("--bvh-up", choices=("y", "z"), default="y")
    args = ap.parse_args(argv)
    if args.list:
        clips = S.list_deepmimic_clips()
        if not clips:
            print("no pybullet_data found (pip install -e '.[retarget]' installs pybullet)")
        for c in clips:
            print(f"{c.stem}\t{c}")
        return 0
    if not args.source:
        ap.error("give a source clip (or --list)")
    fmt = args.format or ("bvh" if args.source.lower().endswith(".bvh") else "deepmimic")
    if fmt == "bvh":
        human = S.read_bvh(args.source, scale=args.bvh_scale, up=args.bvh_up)
    else:
        human = S.read_deepmimic(args.source)
    opts = RetargetOptions(fps=args.fps, amplitude=args.amplitude, time_stretch=args.time_stretch,
                           auto_limits=not args.no_auto, backend=args.backend, smooth=args.smooth,
                           start=args.start, end=args.end)
    res = retarget(human, opts, name=args.name, verbose=True)
    from bezlab.amp.validate import clip_summary
    summary = clip_summary(res.clip)
    info = {k: res.info[k] for k in ("ik_backend", "length_scale", "amplitude", "effective_scale", "froude_time_scale",
                                     "time_stretch", "time_scale", "flights")}
    print(json.dumps({"summary": summary, "retarget": info}, default=float))
    if res.problems:
        print(f"validator: {len(res.problems)} problem(s):")
        for p in res.problems:
            print(f"  - {p}")
    else:
        print("validator: no problems")
    if args.out:
        if res.problems and not args.force:
            print(f"not writing {args.out} (use --force to write it anyway)")
            return 1
        path = res.clip.save(args.out)
        print(f"wrote {path}")
    return 0 if not res.problems else 1


if __name__ == "__main__":
    sys.exit(main())
