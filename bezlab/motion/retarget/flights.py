"""Flights and the floor in a retargeted clip: each flight's centre of mass on one ballistic
parabola (flights joined by a short stance corrected together), and the COM near them never
falling faster than g on a foot on the floor (the floor pushes, it cannot pull). Used by
`bezlab.motion.retarget.build.build_clip`, step 6 of the `bezlab.motion.retarget.core` docstring."""

from __future__ import annotations

import numpy as np

from bezlab.motion.ik import IKError, LegIK
from bezlab.motion.kinematics import BezKinematics, bez_model
from bezlab.motion.retarget.ik import SIDES
from bezlab.motion.retarget.geometry import boundary_state, dilate, hermite_correction, runs
from bezlab.motion.retarget.options import RetargetOptions
from bezlab.motion.retarget.joints import LEGS, continuous_solution
from bezlab.motion.validate import GRAVITY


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


def ballistic_flights(leg: LegIK, opts: RetargetOptions, fps: float, contact, feet_pos, feet_quat,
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


def floor_pushes(leg: LegIK, fps: float, contact, feet_pos, feet_quat, root_pos, root_quat, joints) -> bool:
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
