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
from bezlab.motion.retarget.geometry import (boundary_state, gaussian_filter, hermite_correction, mat_to_quat,
                                             quat_to_mat, rot_z, rotvec_to_mat, runs)
from bezlab.motion.retarget.options import RetargetOptions
from bezlab.motion.validate import GRAVITY
from bezlab.robot import constants as C


# ----------------------------------------------------------------------------- helpers
def dilate(x: np.ndarray, width: int) -> np.ndarray:
    if width < 1:
        return x
    padded = np.pad(x, width, mode="edge")
    return np.max(np.lib.stride_tricks.sliding_window_view(padded, 2 * width + 1), axis=1)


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


# ----------------------------------------------------------------------------- flights
def _flight_com_targets(com, idx, fps: float, n: int, blend: float):
    """The least-squares ballistic parabola [len(idx), 3] through the COM over frames idx (the
    last contact frame to the first one), and per frame the COM target: on the parabola, the
    correction fading out over `blend` s of contact on each side."""
    tau = (idx - idx[0]) / fps
    A = np.stack([np.ones_like(tau), tau], 1)
    par = np.zeros((len(idx), 3))
    for ax in range(3):
        target = com[idx, ax] + (0.5 * GRAVITY * tau ** 2 if ax == 2 else 0.0)
        coef, *_ = np.linalg.lstsq(A, target, rcond=None)
        par[:, ax] = A @ coef - (0.5 * GRAVITY * tau ** 2 if ax == 2 else 0.0)
    e = par - com[idx]
    targets = {int(i): com[i] + e[k] for k, i in enumerate(idx)}
    nb = max(3, int(round(blend * fps)))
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
    return par, targets


def _com_frame(leg: LegIK, com_target, root_quat, start, root_init, near, feet_t: dict, touching: list):
    """Torso position and joints putting the COM on its flight target, or (None, None): with
    every foot on its target, else with only the feet on the floor held (a swinging leg keeps its
    angles and rides with the torso, as a ballistic body does: the exact swing targets of a run at
    full scale ask a leg for more than its reach). Kept only if continuous with `near` (the
    previous frame, and the next one where that is kept)."""
    for feet in (feet_t, {sd: feet_t[sd] for sd in touching}):
        try:
            rp, solved = leg.solve_com(com_target, root_quat, start, root_init, feet, axes=(0, 1, 2), tol=1e-10)
        except IKError:
            continue
        ok = continuous_solution(solved, *near)
        if ok is not None:
            return rp, ok
    return None, None


def _flight_spans(contact, n: int, opts: RetargetOptions) -> list:
    """Frames [idx] of each flight to make ballistic: the last contact frame to the first one
    (a flight at an end of the clip, a run's last take-off, runs to that end)."""
    flight = ~(contact["left"] | contact["right"])
    out = []
    for a, b in runs(flight):
        if not opts.ballistic or b - a < 2 or (a == 0 and b == n - 1):
            continue
        out.append(np.arange(max(a - 1, 0), min(b + 1, n - 1) + 1))
    return out


def _joint_flight_targets(com, spans: list, fps: float, n: int, blend: float):
    """COM targets for all flights at once: on each flight's parabola, and across a stance
    shorter than two blends one quintic from the landing's correction to the next take-off's (a
    run's 7-frame stance: the second flight's blend-in overwrote the first one's landing, which
    then fell at 1.3 g on a foot on the floor). Returns the parabolas and {frame: target}."""
    pars, errs, targets = [], [], {}
    for idx in spans:
        par, t = _flight_com_targets(com, idx, fps, n, blend)
        pars.append(par)
        errs.append(par - com[idx])
        for i in idx:
            targets[int(i)] = t[int(i)]
    nb = max(3, int(round(blend * fps)))
    for k in range(len(spans)):
        # the contact frames before flight k: a blend from 0 (the clip's start, a long stance) or
        # from the previous flight's landing
        prev_end = int(spans[k - 1][-1]) if k > 0 else None
        start = int(spans[k][0])
        if prev_end is None or start - prev_end - 1 >= 2 * nb:
            continue
        d0 = boundary_state(errs[k - 1], len(errs[k - 1]) - 1, -1)
        d1 = boundary_state(errs[k], 0, +1)
        corr = hermite_correction(start - prev_end + 1, d0, d1)
        for j, i in enumerate(range(prev_end + 1, start)):
            targets[i] = com[i] + corr[j + 1]
    return pars, targets


PUSH_MARGIN = 0.3  # m/s^2 above -g the COM keeps on a foot on the floor (the validator allows 0.5 below)


def _floor_only_pushes(z, free, check, fps: float, iters: int = 3000) -> np.ndarray:
    """`z` [n] (COM heights) moved as little as it takes, on `free` frames only, for the second
    difference to stay >= -g at the `check` frames: a floor pushes, it cannot pull (joined to a
    parabola, the COM of a run's take-off fell at 2.7 g on the stance foot). Alternating projections
    onto each constraint (1, -2, 1) / dt^2 >= -g."""
    z = np.asarray(z, float).copy()
    lo = (-GRAVITY + PUSH_MARGIN) / fps ** 2
    w = np.array([1.0, -2.0, 1.0])
    frames = [i for i in np.flatnonzero(check) if 0 < i < len(z) - 1]
    for _ in range(iters):
        worst = 0.0
        for i in frames:
            d = z[i - 1] - 2 * z[i] + z[i + 1] - lo
            if d >= 0:
                continue
            g = w * free[i - 1:i + 2]
            gg = float(g @ g)
            if gg == 0:
                continue
            z[i - 1:i + 2] -= d * g / gg
            worst = min(worst, d)
        if worst > -0.02 / fps ** 2:  # within 0.02 m/s^2 of the bound (PUSH_MARGIN keeps 0.3 in hand)
            break
    return z


def _pushing_targets(com, targets: dict, contact, fps: float) -> dict:
    """`targets` with their heights where a foot is on the floor kept from falling faster than
    gravity (`_floor_only_pushes`); the airborne frames keep their parabola."""
    n = len(com)
    z = com[:, 2].copy()
    free = np.zeros(n)
    for i, t in targets.items():
        z[i] = t[2]
        free[i] = 1.0
    on = contact["left"] | contact["right"]
    z = _floor_only_pushes(z, free * on, on, fps)  # an airborne frame keeps its parabola
    out = {}
    for i, t in targets.items():
        out[i] = np.array([t[0], t[1], z[i]])
    return out


def _solve_flight_frames(leg, targets: dict, contact, feet_pos, feet_quat, root_pos, root_quat, joints,
                         swing_on_target: bool = True, chain: bool = True) -> bool:
    """Put the COM on `targets` frame by frame (root_pos, joints in place); False (nothing kept
    for the frame that failed) where the legs reach a target only on another branch or not at all.
    Without `swing_on_target` only the feet in contact are held (a swinging leg rides along);
    without `chain` each frame starts from its own joints (small corrections stay on their branch)."""
    n = len(joints)
    for i in sorted(targets):
        # warm-started from the previous frame as finally set: the leg IK stays on its branch
        start = joints[i].copy()
        if chain and i - 1 in targets:
            start[LEGS] = joints[i - 1, LEGS]
        kept = i + 1 < n and i + 1 not in targets  # the next frame stays as it is
        near = (joints[i - 1] if i > 0 else joints[i], joints[i + 1] if kept else None)
        touching = [sd for sd in SIDES if contact[sd][i]]
        rp, ok = _com_frame(leg, targets[i], root_quat[i], start, root_pos[i], near,
                            {sd: (feet_pos[sd][i], feet_quat[sd][i]) for sd in (SIDES if swing_on_target else touching)},
                            touching)
        if ok is None:
            return False
        root_pos[i], joints[i] = rp, ok
    return True


def _flight_facts(idx, par, fps: float, ballistic: bool) -> dict:
    """Start, end, duration, take-off speed, apex and distance of one flight's parabola."""
    T_f = (idx[-1] - idx[0]) / fps
    vz = float((par[1, 2] - par[0, 2]) * fps + 0.5 * GRAVITY / fps)
    return {"start_s": round(idx[0] / fps, 4), "end_s": round(idx[-1] / fps, 4), "ballistic": ballistic,
            "duration_s": round(T_f, 4), "takeoff_vz": round(vz, 4),
            "apex_above_takeoff_m": round(float(par[:, 2].max() - par[0, 2]), 5),
            "distance_m": round(float(np.linalg.norm(par[-1, :2] - par[0, :2])), 5)}


def _clusters(spans: list, nb: int) -> list:
    """The flights' spans in groups joined by stances shorter than two blends of nb frames (their
    blends would overlap); the groups' blends do not."""
    groups = []
    for idx in spans:
        if groups and idx[0] - groups[-1][-1][-1] - 1 < 2 * nb:
            groups[-1].append(idx)
        else:
            groups.append([idx])
    return groups


def _ballistic_flights(leg: LegIK, opts: RetargetOptions, fps: float, contact, feet_pos, feet_quat,
                       root_pos, root_quat, joints) -> list:
    """While neither foot touches, put the centre of mass on a ballistic parabola (root_pos and
    joints updated in place, feet kept on their targets); returns facts about each flight. Flights
    joined by short stances together (`_joint_flight_targets`, the floor only pushing); where that
    fails, one by one."""
    n = len(joints)
    spans = _flight_spans(contact, n, opts)
    clipk = BezKinematics(bez_model())
    flights = []
    for group in _clusters(spans, max(3, int(round(opts.flight_blend * fps)))):
        before = (root_pos.copy(), joints.copy())
        com = clipk.com(clipk.qpos(root_pos, root_quat, joints))
        pars, targets = _joint_flight_targets(com, group, fps, n, opts.flight_blend)
        targets = _pushing_targets(com, targets, contact, fps)
        if _solve_flight_frames(leg, targets, contact, feet_pos, feet_quat, root_pos, root_quat, joints):
            flights += [_flight_facts(idx, par, fps, True) for idx, par in zip(group, pars)]
            continue
        root_pos[:], joints[:] = before
        for idx in group:
            com = clipk.com(clipk.qpos(root_pos, root_quat, joints))
            par, targets = _flight_com_targets(com, idx, fps, n, opts.flight_blend)
            kept = (root_pos.copy(), joints.copy())
            ballistic = _solve_flight_frames(leg, targets, contact, feet_pos, feet_quat, root_pos, root_quat, joints)
            if not ballistic:
                # a COM target the legs reach only on another branch (or not at all): the whole flight
                # keeps the IK's motion, continuous but not ballistic (the validator says so)
                root_pos[:], joints[:] = kept
            flights.append(_flight_facts(idx, par, fps, ballistic))
    return flights


def _pushed_from_below(z, a: int, b: int, fps: float) -> np.ndarray:
    """`z` [n] over frames a..b replaced by the highest curve under it whose second difference
    stays >= -g (+ PUSH_MARGIN): the lower convex hull of z + g t^2 / 2. It only lowers the COM
    (bending the stance knee; a straight stance leg cannot raise it) and keeps both ends."""
    g = GRAVITY - PUSH_MARGIN
    t = np.arange(a, b + 1) / fps
    w = z[a:b + 1] + 0.5 * g * t ** 2
    hull = [0]
    for k in range(1, len(w)):
        # Andrew's monotone chain, lower side: drop points above the chord to the new one
        while len(hull) >= 2:
            i, j = hull[-2], hull[-1]
            if (w[j] - w[i]) * (t[k] - t[i]) >= (w[k] - w[i]) * (t[j] - t[i]):
                hull.pop()
            else:
                break
        hull.append(k)
    out = np.asarray(z, float).copy()
    out[a:b + 1] = np.interp(t, t[hull], w[hull]) - 0.5 * g * t ** 2
    return out


PUSH_WINDOW = 0.1  # s each side of a frame where the floor would pull, over which the COM is lowered


def _floor_pushes(leg: LegIK, fps: float, contact, feet_pos, feet_quat, root_pos, root_quat, joints) -> bool:
    """Where a foot is on the floor but the COM falls faster than gravity (a kicking leg swung down
    dropped the DeepMimic kick's COM at 2.5 g), lower the COM before it as little as it takes
    (`_pushed_from_below`, over `PUSH_WINDOW` s around it) with the feet in contact held; root_pos
    and joints in place, kept only if every frame solves (continuously). Whether it changed them."""
    clipk = BezKinematics(bez_model())
    com = clipk.com(clipk.qpos(root_pos, root_quat, joints))
    on = contact["left"] | contact["right"]
    acc = np.zeros(len(com))
    acc[1:-1] = np.diff(com[:, 2], n=2) * fps ** 2
    bad = on & (acc < -GRAVITY + PUSH_MARGIN)
    bad[[0, -1]] = False
    if not bad.any():
        return False
    free = (dilate(bad.astype(float), int(round(PUSH_WINDOW * fps))) > 0) & on
    z = com[:, 2].copy()
    for a, b in runs(free):
        z = _pushed_from_below(z, a, b, fps)
    targets = {int(i): np.array([com[i, 0], com[i, 1], z[i]]) for i in np.flatnonzero(np.abs(z - com[:, 2]) > 1e-7)}
    before = (root_pos.copy(), joints.copy())
    # a kicking foot is off its exact target (out of reach): it rides along, and the stance foot stays
    if _solve_flight_frames(leg, targets, contact, feet_pos, feet_quat, root_pos, root_quat, joints, False, False):
        return True
    root_pos[:], joints[:] = before
    return False


# ----------------------------------------------------------------------------- one pass
def _body(ha, geo, ik, leg, opts, p: RetargetPass, lean, dyaw, contact, feet_pos, feet_quat, ready, joints_direct):
    """Torso targets (tilt scaled by `lean`, turned by `dyaw`), the whole-body IK and the legs put exactly on their
    feet: torso_pos, torso_quat, root_pos, root_quat, joints and the frames a foot in contact was
    missed (`_track_feet`). `feet_pos` may be pulled into a swinging leg's reach (in place)."""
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
    return torso_pos, torso_quat, root_pos, root_quat, joints, missed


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
    hip_r, heading, yaw, R_torso = _torso_targets(ha, geo, opts, p)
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
        missed = body[-1]
        if not missed.any() or attempt == opts.lean_passes:
            break
        # a stance leg that cannot reach (a side kick's trunk leans 94 deg, past the stance hip's
        # roll range): lean less there, by human frame so that every round agrees
        hit = np.zeros(len(lean))
        hit[np.clip(np.round(x[missed]).astype(int), 0, len(lean) - 1)] = 1.0
        hit = gaussian_filter(dilate(hit, max(1, int(round(0.05 * ha.fps)))), 0.03 * ha.fps)
        lean *= 1.0 - 0.3 * np.clip(hit / max(hit.max(), 1e-9), 0.0, 1.0)
    torso_pos, torso_quat, root_pos, root_quat, joints, missed = body
    flights = _ballistic_flights(leg, opts, fps, contact, feet_pos, feet_quat, root_pos, root_quat, joints)
    pushed = _floor_pushes(leg, fps, contact, feet_pos, feet_quat, root_pos, root_quat, joints)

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
