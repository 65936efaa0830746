"""One retargeting pass (`build_clip`): from a `HumanAnalysis` at a given amplitude and time warp to a
robot clip, steps 3 to 7 of the `bezlab.motion.retarget.core` docstring (scaling, robot targets, inverse
kinematics, flights, joint limits; the feet's targets are in `bezlab.motion.retarget.feet`).
`bezlab.motion.retarget.core.retarget` calls it once per round, with a smaller amplitude or a slower warp
each time, until the clip fits the servo limits."""

from __future__ import annotations

import math

import numpy as np

from bezlab.motion.clip import MotionClip
from bezlab.motion.ik import IKError, LegIK
from bezlab.motion.kinematics import BezKinematics, bez_model
from bezlab.motion.retarget.feet import feet_targets
from bezlab.motion.retarget.human import BezGeometry, HumanAnalysis, interp_frames, RetargetPass, robot_timeline
from bezlab.motion.retarget.ik import SIDES
from bezlab.motion.retarget.geometry import dilate, gaussian_filter, mat_to_quat, rot_z, rotvec_to_mat
from bezlab.motion.retarget.flights import ballistic_flights, floor_pushes
from bezlab.motion.retarget.joints import LEGS, continuous_solution
from bezlab.motion.retarget.options import RetargetOptions
from bezlab.robot import constants as C
from bezlab.robot.rotations import quat_to_mat


# ----------------------------------------------------------------------------- torso
def _torso_targets(ha: HumanAnalysis, geo: BezGeometry, opts: RetargetOptions, p: RetargetPass, lean=None,
                   dyaw=None):
    """Hip centre [n, 3], slow heading, trunk yaw [n] and trunk rotation [n, 3, 3]; `lean` [T]
    (human frames, None: 1) scales the trunk's tilt further where a stance leg cannot follow it,
    `dyaw` [n] (None: 0) turns the trunk into its stance hips' yaw range (`_yaw_in_hip_range`)."""
    hip_h = (p.pts(ha, "left_hip") + p.pts(ha, "right_hip")) / 2
    hip_r = np.zeros((p.n, 3))
    hip_r[:, :2] = p.Sh * hip_h[:, :2]
    hip_r[:, 2] = geo.hip_rest_height + p.Sc * (hip_h[:, 2] - ha.floor - ha.leg_length)
    # headings: the slow heading of the trunk kept, deviations from it scaled like other angles
    heading_h = gaussian_filter(ha.trunk_yaw, opts.heading_smooth * ha.fps)
    heading = interp_frames(heading_h, p.x)
    yaw = gaussian_filter(heading + p.beta * (interp_frames(ha.trunk_yaw, p.x) - heading), p.sig)
    lean = np.ones(len(ha.trunk_yaw)) if lean is None else lean
    tilt = gaussian_filter((p.beta * interp_frames(lean, p.x))[:, None] * interp_frames(ha.trunk_tilt, p.x), p.sig)
    if dyaw is not None:
        yaw = yaw + dyaw
    R_torso = rot_z(yaw) @ rotvec_to_mat(tilt)
    hip_r = gaussian_filter(hip_r, p.sig)
    return hip_r, heading, yaw, R_torso


def _hip_joints(geo: BezGeometry, torso_pos, R_torso, sign: float) -> np.ndarray:
    """One hip joint's position [n, 3] (sign +1 left, -1 right) for torso poses."""
    return torso_pos + np.einsum("tij,j->ti", R_torso, geo.hip_offset + np.array([0, sign * geo.hip_half_width, 0]))


def _lower_for_reach(geo: BezGeometry, hip_r, R_torso, feet_pos: dict, contact: dict, sig: float) -> np.ndarray:
    """Torso position [n, 3] from the hip centre, lowered where a leg could not reach its foot on
    the floor. Only feet in contact count: lowering for a kick's foot out in front (lowered to its
    height) sank the torso 0.13 m and took the stance foot out of its leg's reach."""
    torso_pos = hip_r - np.einsum("tij,j->ti", R_torso, geo.hip_offset)
    drop = np.zeros(len(torso_pos))
    reach = 0.97 * geo.max_reach
    for sd, sign in (("left", 1.0), ("right", -1.0)):
        dvec = feet_pos[sd] - _hip_joints(geo, torso_pos, R_torso, sign)
        horiz = np.sum(dvec[:, :2] ** 2, 1)
        need = np.sqrt(np.maximum(reach ** 2 - horiz, 0.0))
        drop = np.maximum(drop, np.where(contact[sd], np.maximum(-dvec[:, 2] - need, 0.0), 0.0))
    if drop.any():
        drop = gaussian_filter(dilate(drop, max(1, int(round(2 * sig)))), sig)
        torso_pos[:, 2] -= drop  # the legs are too short: bend the knees (lower the torso)
    return torso_pos


def _swing_in_reach(geo: BezGeometry, torso_pos, R_torso, feet_pos: dict, contact: dict, sig: float) -> None:
    """Pull (in place) a swinging foot's target towards its hip joint where it is out of the
    leg's reach (a kick at full scale reaches further than Bez's leg), the pull low-passed so the
    foot's path stays smooth; the torso is not moved for it."""
    reach = 0.93 * geo.max_reach  # under the stance's 0.97: the low-pass spreads the pull thinner
    for sd, sign in (("left", 1.0), ("right", -1.0)):
        hip_j = _hip_joints(geo, torso_pos, R_torso, sign)
        dvec = feet_pos[sd] - hip_j
        d = np.linalg.norm(dvec, axis=1)
        pull = np.where(contact[sd], 0.0, np.maximum(d - reach, 0.0))
        if pull.any():
            pull = gaussian_filter(dilate(pull, max(1, int(round(2 * sig)))), sig) * ~contact[sd]
            feet_pos[sd] -= (pull / np.maximum(d, 1e-9))[:, None] * dvec


# foot yaw minus torso yaw per radian of <side>_leg_motor_0 (the model's axes, ready pose)
HIP_YAW_SIGN = {"left": -1.0, "right": 1.0}
HIP_YAW_MARGIN = 0.25  # rad inside the hip-yaw range: the trunk's tilt and the low-pass take some


def _foot_yaw(R: np.ndarray, near: np.ndarray) -> np.ndarray:
    """Heading [n] of foot rotations [n, 3, 3] (rot_z(yaw) @ rot_y(pitch)), the turn nearest `near`."""
    return near + np.angle(np.exp(1j * (np.arctan2(R[:, 1, 0], R[:, 0, 0]) - near)))


def _hip_yaw_range(sd: str) -> tuple[float, float]:
    """Foot yaw minus torso yaw that <side>'s hip yaw joint reaches, less the margin."""
    lo, hi = sorted(HIP_YAW_SIGN[sd] * np.array(C.JOINT_LIMITS[f"{sd}_leg_motor_0"]))
    return lo + HIP_YAW_MARGIN, hi - HIP_YAW_MARGIN


def _yaw_in_hip_range(yaw, feet_R: dict, contact: dict, sig: float) -> np.ndarray:
    """The turn [n] that keeps the trunk's yaw within the hip-yaw range of every foot in contact
    (a roundhouse kick turns the human's pelvis 96 deg over its stance foot; Bez's hip turns 75)."""
    lo, hi = np.full(len(yaw), -np.inf), np.full(len(yaw), np.inf)
    for sd in SIDES:
        fy = _foot_yaw(feet_R[sd], yaw)
        a, b = _hip_yaw_range(sd)
        lo = np.where(contact[sd], np.maximum(lo, fy - b), lo)
        hi = np.where(contact[sd], np.minimum(hi, fy - a), hi)
    apart = lo > hi  # feet turned too far apart for both hips: halfway between their ranges
    mid = np.where(apart, 0.5 * (np.where(apart, lo, 0.0) + np.where(apart, hi, 0.0)), yaw)
    return gaussian_filter(np.clip(mid, np.minimum(lo, hi), np.maximum(lo, hi)) - yaw, sig)


def _swing_yaw_in_hip_range(yaw, feet_R: dict, contact: dict, sig: float) -> None:
    """Turn (in place) each swinging foot's target into its hip's yaw range about the trunk (a
    kicking foot pointing up has no good heading: the human's swung it 300 deg)."""
    for sd in SIDES:
        rel = _foot_yaw(feet_R[sd], yaw) - yaw
        a, b = _hip_yaw_range(sd)
        turn = gaussian_filter(np.where(contact[sd], 0.0, np.clip(rel, a, b) - rel), sig) * ~contact[sd]
        feet_R[sd] = rot_z(turn) @ feet_R[sd]


# ----------------------------------------------------------------------------- joints
def _direct_joints(ha: HumanAnalysis, p: RetargetPass, ready: np.ndarray) -> dict:
    """Arm and head joints [n], straight from the human's angles (no IK), within their limits."""
    joints_direct = {}
    for jn, series in ha.arms.items():
        v = (1 - p.beta) * ready[C.JOINT_NAMES.index(jn)] + p.beta * interp_frames(series, p.x)
        joints_direct[jn] = gaussian_filter(v, p.sig)
    joints_direct["head_motor_1"] = gaussian_filter(p.beta * interp_frames(ha.head_pitch, p.x), p.sig)
    joints_direct["head_motor_0"] = np.zeros(p.n)
    for jn in joints_direct:
        lo, hi = C.JOINT_LIMITS[jn]
        joints_direct[jn] = np.clip(joints_direct[jn], lo, hi)
    return joints_direct


SWING_WEIGHT = 0.1  # a swinging foot's weight in the whole-body IK, against 1 for a foot in contact


def _solve_ik(ik, ready, torso_pos, torso_quat, feet_pos, feet_quat, joints_direct, step: float | None = None,
              contact=None):
    """Whole-body IK frame by frame, each warm-started from the previous one and (with `step`)
    kept within `step` rad of it: root positions [n, 3], root quaternions [n, 4] and joints [n, J].
    With `contact`, a swinging foot weighs SWING_WEIGHT: at full weight a side kick's foot rolled
    the torso 65 deg whatever its target, and took the stance foot out of its leg's reach (the
    swinging foot is put on its target exactly afterwards, where it can be)."""
    m = ik.model
    kin = BezKinematics(m)
    qposadr = kin.joint_qpos
    root = kin.root_qpos
    posture = m.qpos0.copy()
    posture[qposadr] = ready
    q = posture.copy()
    q[root:root + 3] = torso_pos[0]
    q[root + 3:root + 7] = torso_quat[0]
    n = len(torso_pos)
    Q = np.zeros((n, m.nq))
    for i in range(n):
        feet_t = {sd: (feet_pos[sd][i], feet_quat[sd][i],
                       1.0 if contact is None or contact[sd][i] else SWING_WEIGHT) for sd in SIDES}
        for jn, v in joints_direct.items():
            q[qposadr[C.JOINT_NAMES.index(jn)]] = v[i]
            posture[qposadr[C.JOINT_NAMES.index(jn)]] = v[i]
        # the first frame may go anywhere from the ready pose; later ones stay near their predecessor
        q = ik.solve(q, torso_pos[i], torso_quat[i], feet_t, posture, step=step if i > 0 else None)
        Q[i] = q
    return Q[:, root:root + 3].copy(), Q[:, root + 3:root + 7].copy(), Q[:, qposadr].copy()


def _smooth_root(root_pos, root_quat, sig: float):
    """The whole-body IK's torso pose low-passed like the legs (quaternions kept in one
    hemisphere, then renormalised): the legs are solved exactly against it next, and a torso
    that wobbles from frame to frame would pass its wobble to every leg joint."""
    q = root_quat * np.where(np.sum(root_quat * root_quat[:1], axis=1) < 0, -1.0, 1.0)[:, None]
    q = gaussian_filter(q, sig)
    return gaussian_filter(root_pos, sig), q / np.linalg.norm(q, axis=1, keepdims=True)


EXACT_SWING_HEIGHT = (0.015, 0.045)  # m of a swinging foot above its lock height: exact below, IK's above


def _exactness(feet_pos, contact, sig: float) -> dict:
    """Per side [n]: how far the leg is put exactly on its foot's target (1) rather than left at
    the low-passed whole-body solution (0): 1 in contact and near the floor (a swinging sole
    strayed 25 mm below the floor after a run's take-off), fading out as the foot rises (a
    kicking foot is out of exact reach, and toggling between the two kicked the centre of mass
    at 2.5 g)."""
    out = {}
    lo, hi = EXACT_SWING_HEIGHT
    for sd in SIDES:
        z = feet_pos[sd][:, 2]
        base = float(np.min(z[contact[sd]])) if contact[sd].any() else float(z.min())
        w = np.clip((hi - (z - base)) / (hi - lo), 0.0, 1.0)
        out[sd] = np.where(contact[sd], 1.0, np.clip(gaussian_filter(w, sig), 0.0, 1.0))
    return out


def _leg_on_target(leg: LegIK, i: int, sd: str, feet_pos, feet_quat, root_pos, root_quat, joints):
    """Frame i's joints with <sd>'s leg exactly on its foot's target, continuous with frame i-1, or
    None. Started from the whole-body solution, then from frame i-1's leg (a nearly straight
    stance knee let the leg IK cross to the reversed knee from the former, 1 rad away)."""
    cols = leg.leg_cols[sd]
    starts = [joints[i]]
    if i > 0:
        starts.append(joints[i].copy())
        starts[-1][cols] = joints[i - 1, cols]
    for start in starts:
        try:
            solved = leg.solve(root_pos[i], root_quat[i], start, {sd: (feet_pos[sd][i], feet_quat[sd][i])}, tol=1e-10)
        except IKError:
            continue
        q = joints[i].copy()
        q[cols] = solved[cols]
        ok = continuous_solution(q, joints[i - 1] if i > 0 else joints[i], cols=cols)
        if ok is not None:
            return ok
    return None


def _track_feet(leg: LegIK, feet_pos, feet_quat, root_pos, root_quat, joints, contact, exact) -> np.ndarray:
    """Each leg on its foot's target (the project's leg IK, the legs independent given the torso
    pose) as far as `exact` [n] per side says, blended with the low-passed whole-body solution;
    joints updated in place. A frame the leg IK cannot solve, or whose solution jumps away from
    the previous frame's (another branch of the leg's IK, a limit-to-limit flip), keeps the
    whole-body solution; returns the frames where a foot in contact was so missed [n] bool."""
    missed = np.zeros(len(joints), bool)
    for i in range(len(joints)):
        for sd in SIDES:
            w = float(exact[sd][i])
            if w <= 1e-6:
                continue
            cols = leg.leg_cols[sd]
            ok = _leg_on_target(leg, i, sd, feet_pos, feet_quat, root_pos, root_quat, joints)
            if ok is None:
                missed[i] |= bool(contact[sd][i])
                continue
            joints[i, cols] = w * ok[cols] + (1 - w) * joints[i, cols]
    return missed


# ----------------------------------------------------------------------------- one pass
def _body(ha, geo, ik, leg, opts, p: RetargetPass, lean, dyaw, contact, feet_pos, feet_quat, ready, joints_direct):
    """Torso targets (tilt scaled by `lean`, turned by `dyaw`), the whole-body IK and the legs put exactly on their
    feet: torso_pos, torso_quat, root_pos, root_quat, joints, the frames a foot in contact was
    missed (`_track_feet`) and the feet's positions, a swinging foot pulled into its leg's reach
    (a copy: each pass pulls from the same targets)."""
    feet_pos = {sd: v.copy() for sd, v in feet_pos.items()}
    hip_r, _, _, R_torso = _torso_targets(ha, geo, opts, p, lean, dyaw)
    torso_pos = _lower_for_reach(geo, hip_r, R_torso, feet_pos, contact, p.sig)
    _swing_in_reach(geo, torso_pos, R_torso, feet_pos, contact, p.sig)
    torso_quat = mat_to_quat(R_torso)
    root_pos, root_quat, joints = _solve_ik(ik, ready, torso_pos, torso_quat, feet_pos, feet_quat, joints_direct,
                                            opts.max_ik_step, contact)
    # the legs low-passed like the targets: where the targets cannot all be reached the IK may still
    # alternate between two poses from frame to frame, which no servo follows (contacts are re-locked next)
    joints[:, LEGS] = gaussian_filter(joints[:, LEGS], p.sig)
    root_pos, root_quat = _smooth_root(root_pos, root_quat, p.sig)
    # the whole-body IK pulls the torso towards a swinging foot (weight 0.1): a kick's stance leg
    # was then out of reach of its lock for eight frames, its sole sliding 0.1 m/s; bend it instead
    R_root = quat_to_mat(root_quat)
    root_pos = _lower_for_reach(geo, root_pos + np.einsum("tij,j->ti", R_root, geo.hip_offset), R_root,
                                feet_pos, contact, p.sig)
    missed = _track_feet(leg, feet_pos, feet_quat, root_pos, root_quat, joints, contact,
                         _exactness(feet_pos, contact, p.sig))
    return torso_pos, torso_quat, root_pos, root_quat, joints, missed, feet_pos


def build_clip(ha: HumanAnalysis, geo: BezGeometry, ik, opts: RetargetOptions, amplitude: float,
           warp: np.ndarray, name: str, horizontal: float = 1.0) -> tuple[MotionClip, dict]:
    s = geo.leg_length / ha.leg_length
    Sc = amplitude * s
    froude = math.sqrt(Sc)
    T_h = (len(ha.trunk_yaw) - 1) / ha.fps
    fps = opts.fps
    x = robot_timeline(ha, froude, warp, fps)
    p = RetargetPass(s=s, Sc=Sc, Sh=horizontal * Sc, froude=froude, beta=amplitude, x=x, n=len(x), sig=opts.smooth * fps)

    # ---- robot targets: feet (locked in contact), arms and head; the torso's, the IK and the
    # exact feet in `_body`, leaning less where a stance foot is out of its leg's reach
    _, heading, yaw, _ = _torso_targets(ha, geo, opts, p)  # the feet's headings; the torso's own in `_body`
    contact = {sd: interp_frames(ha.contact[sd].astype(float), x) > 0.5 for sd in SIDES}
    feet_pos, feet_R, phases = feet_targets(ha, geo, opts, p, contact, heading, yaw)
    dyaw = _yaw_in_hip_range(yaw, feet_R, contact, p.sig)
    _swing_yaw_in_hip_range(yaw + dyaw, feet_R, contact, p.sig)
    feet_quat = {sd: mat_to_quat(feet_R[sd]) for sd in SIDES}
    ready = np.array(C.ready_pose_vector())
    joints_direct = _direct_joints(ha, p, ready)
    leg = LegIK(bez_model())
    lean = np.ones(len(ha.trunk_yaw))
    for attempt in range(opts.lean_passes + 1):
        body = _body(ha, geo, ik, leg, opts, p, lean, dyaw, contact, feet_pos, feet_quat, ready, joints_direct)
        missed = body[5]
        if not missed.any() or attempt == opts.lean_passes:
            break
        # a stance leg that cannot reach (a side kick's trunk leans 94 deg, past the stance hip's
        # roll range): lean less there, by human frame so that every round agrees
        hit = np.zeros(len(lean))
        hit[np.clip(np.round(x[missed]).astype(int), 0, len(lean) - 1)] = 1.0
        hit = gaussian_filter(dilate(hit, max(1, int(round(0.05 * ha.fps)))), 0.03 * ha.fps)
        lean *= 1.0 - 0.3 * np.clip(hit / max(hit.max(), 1e-9), 0.0, 1.0)
    torso_pos, torso_quat, root_pos, root_quat, joints, missed, feet_pos = body
    flights = ballistic_flights(leg, opts, fps, contact, feet_pos, feet_quat, root_pos, root_quat, joints)
    pushed = floor_pushes(leg, fps, contact, feet_pos, feet_quat, root_pos, root_quat, joints)

    # ---- limits
    for k, jn in enumerate(C.JOINT_NAMES):
        lo, hi = C.JOINT_LIMITS[jn]
        joints[:, k] = np.clip(joints[:, k], lo, hi)
    meta = {"generator": "bezlab.motion.retarget.core", "source": ha.motion.source, "source_format": ha.motion.meta.get("format"),
            "ik_backend": ik.name, "human_leg_length_m": round(ha.leg_length, 5), "bez_leg_length_m": round(geo.leg_length, 5),
            "length_scale": s, "amplitude": amplitude, "horizontal": horizontal, "effective_scale": Sc,
            "froude_time_scale": froude,
            "time_stretch": float(np.max(warp)), "time_stretch_min": float(np.min(warp)),
            "time_scale": froude * float(np.max(warp)), "human_duration_s": T_h,
            "contact_phases": {sd: [[a / fps, b / fps] for a, b in phases[sd]] for sd in SIDES},
            "flights": flights, "com_lowered_where_floor_pulled": pushed}
    clip = MotionClip(fps, root_pos, root_quat, joints, name=name, meta=meta)
    if opts.debug:
        meta["_targets"] = {"torso_pos": torso_pos, "torso_quat": torso_quat, "feet_pos": feet_pos,
                            "feet_quat": feet_quat, "contact": contact, "x": x}
    return clip, meta
