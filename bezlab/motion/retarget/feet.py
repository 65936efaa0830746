"""Foot targets of one retargeting pass (step 4 of the `bezlab.motion.retarget.core` docstring): a foot in
contact is locked flat at one place and heading, pitching about its toe or heel line; a swinging
foot moves from the lift-off pivot to the touch-down pivot while clear of the floor."""

from __future__ import annotations

import numpy as np

from bezlab.motion.retarget.geometry import gaussian_filter, rot_y, rot_z, runs, smoothstep, wrap_angle
from bezlab.motion.retarget.human import BezGeometry, HumanAnalysis, interp_frames, RetargetPass
from bezlab.motion.retarget.ik import SIDES
from bezlab.motion.retarget.options import RetargetOptions


# ----------------------------------------------------------------------------- helpers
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


# ----------------------------------------------------------------------------- feet
def _mapped_feet(ha: HumanAnalysis, geo: BezGeometry, opts: RetargetOptions, p: RetargetPass, heading, yaw):
    """Per side: foot yaw [n] and the mapped ankle [n, 3], kept apart across the heading."""
    fyaws, mappeds = {}, {}
    for sd in SIDES:
        sign = 1.0 if sd == "left" else -1.0
        # the deviation from the heading wrapped: a kicking foot pointing up has no good yaw, and
        # unwrapped through that it ended a kick 360 deg off (the landing foot turned a full circle)
        dev = np.unwrap(wrap_angle(interp_frames(ha.foot_yaw[sd], p.x) - heading))
        fyaws[sd] = gaussian_filter(heading + p.beta * wrap_angle(dev), p.sig)
        ank = p.pts(ha, f"{sd}_ankle")
        corr = np.stack([np.full(p.n, geo.foot_rest[sd][0]),
                         np.full(p.n, geo.foot_rest[sd][1] - sign * p.Sh * ha.hip_half_width), np.zeros(p.n)], 1)
        mp = np.zeros((p.n, 3))
        mp[:, :2] = p.Sh * ank[:, :2] + np.einsum("tij,tj->ti", rot_z(fyaws[sd]), corr)[:, :2]
        mp[:, 2] = geo.foot_height + p.Sc * (ank[:, 2] - ha.rest[f"{sd}_ankle"])
        mappeds[sd] = mp
    lat = np.stack([-np.sin(yaw), np.cos(yaw)], 1)
    sep = np.sum((mappeds["left"][:, :2] - mappeds["right"][:, :2]) * lat, 1)
    short = gaussian_filter(np.maximum(opts.min_foot_distance - sep, 0.0), p.sig)
    for sd, sign in (("left", 1.0), ("right", -1.0)):
        mappeds[sd][:, :2] += (sign * 0.5 * short)[:, None] * lat
    return fyaws, mappeds


def _contact_locks(geo: BezGeometry, opts: RetargetOptions, sd: str, cruns, fyaw, mapped, pitch):
    """One flat lock [(x, y), yaw] per contact phase, and the first frames of the phases that
    land where the previous one took off."""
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
    return locks, still


def _place_contacts(geo: BezGeometry, sd: str, cruns, locks, pitch, pos, R) -> dict:
    """Fill pos, R over the contact phases (at the lock, pitching about the toe or heel line);
    returns each phase's end frames -> (pivot in the world, pivot in the foot, yaw), where the
    neighbouring swings start and end."""
    ref_of = {}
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
    return ref_of


def _gate(u, lift, two_sided: bool, slip_clearance: float, ramp: float):
    """Progress 0 -> 1 across the floor, only while the sole is clear of it."""
    free = np.flatnonzero(lift >= slip_clearance)
    if len(free) >= 2:
        # by progress, not frame order: before a clip's first contact u runs from 1 down to 0
        u0, u1 = u[free].min(), u[free].max()
        if not two_sided:
            u1 = 1.0
        return smoothstep((u - u0) / max(u1 - u0, 1e-6))
    g = 0.6 * ramp
    return smoothstep((u - g) / max((1 - 2 * g) if two_sided else (1 - g), 1e-6))


def _swing_between(opts, idx, prev, nxt, ref_of, human_lift, clear_min, ramp):
    """A swing from the lift-off pivot (frame prev) to the touch-down pivot (frame nxt): sole
    reference point (x, y) and in the foot frame, yaw and sole height."""
    (A, A_loc, psiA), (B, B_loc, psiB) = ref_of[prev], ref_of[nxt]
    u = (idx - prev) / (nxt - prev)
    env = smoothstep(u / ramp) * smoothstep((1 - u) / ramp)
    env_h = smoothstep(u / 0.15) * smoothstep((1 - u) / 0.15)  # the human's lift, joined at the ends
    lift = np.maximum(env_h * human_lift, env * clear_min)
    q = _gate(u, lift, True, opts.slip_clearance, ramp)
    ref_xy = A[:2] + np.outer(q, B[:2] - A[:2])
    ref_loc = A_loc + np.outer(q, B_loc - A_loc)
    yw = psiA + (psiB - psiA) * q
    return ref_xy, ref_loc, yw, lift


def _swing_at_end(geo, opts, sd, idx, j, ref_of, fyaw, mapped, pt, human_lift, clear_min, ramp):
    """A swing at an end of the clip: the mapped foot, joined to the neighbouring lock (frame j,
    None without one); the same results as `_swing_between`."""
    ref_loc = np.broadcast_to(geo.centre[sd], (len(idx), 3)).copy()
    yw = fyaw[idx].copy()
    off, _ = _foot_pose(geo, sd, np.zeros((len(idx), 3)), ref_loc, yw, pt)
    ref_xy = mapped[idx, :2] - off[:, :2]
    lift = np.maximum(human_lift, clear_min)
    if j is not None:
        B, B_loc, psiB = ref_of[j]
        u = np.abs(idx - j) / (len(idx) + 1)        # 0 at the lock
        lift = smoothstep(u / ramp) * lift
        q = _gate(u, lift, False, opts.slip_clearance, ramp)
        ref_loc = B_loc + q[:, None] * (ref_loc - B_loc)
        ref_xy = B[:2] + q[:, None] * (ref_xy - B[:2])
        yw = psiB + q * (yw - psiB)
    return ref_xy, ref_loc, yw, lift


def _place_swings(geo, opts, sd, c, airborne, ref_of, still, fyaw, mapped, pitch, lift_all, pos, R):
    """Fill pos, R over the swing phases (contact c False), each from the lift-off pivot to the
    touch-down pivot."""
    n = len(c)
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
        if prev is not None and nxt is not None:
            ref_xy, ref_loc, yw, lift = _swing_between(opts, idx, prev, nxt, ref_of, human_lift, clear_min, ramp)
        else:
            j = nxt if nxt is not None else prev
            ref_xy, ref_loc, yw, lift = _swing_at_end(geo, opts, sd, idx, j, ref_of, fyaw, mapped, pt, human_lift,
                                                      clear_min, ramp)
        # place the pivot so that the lowest sole corner is at `lift`
        Rw = rot_z(yw) @ rot_y(pt)
        cz = np.einsum("tij,cj->tci", Rw, geo.corners[sd])[..., 2]
        refz = np.einsum("tij,tj->ti", Rw, ref_loc)[:, 2]
        ref_w = np.concatenate([ref_xy, (lift - (cz.min(axis=1) - refz))[:, None]], axis=1)
        p_, R_ = _foot_pose(geo, sd, ref_w, ref_loc, yw, pt)
        pos[idx], R[idx] = p_, R_


def feet_targets(ha: HumanAnalysis, geo: BezGeometry, opts: RetargetOptions, p: RetargetPass, contact: dict,
                  heading, yaw):
    """Per side: foot positions [n, 3], rotations [n, 3, 3] and contact phases [(first, last)]."""
    fyaws, mappeds = _mapped_feet(ha, geo, opts, p, heading, yaw)
    feet_pos, feet_R, phases = {}, {}, {}
    airborne = ~(contact["left"] | contact["right"])
    for sd in SIDES:
        fyaw, mapped = fyaws[sd], mappeds[sd]
        fpitch_raw = p.beta * interp_frames(ha.foot_pitch[sd], p.x)
        lift_all = p.Sc * gaussian_filter(interp_frames(ha.foot_height[sd], p.x), p.sig)
        c = contact[sd]
        pitch = gaussian_filter(_deadband(fpitch_raw, p.beta * opts.pitch_deadband), p.sig)
        pos = np.zeros((p.n, 3))
        R = np.zeros((p.n, 3, 3))
        # contact phases: one flat lock (x, y, yaw) each, pitching about the toe or heel line
        cruns = runs(c)
        locks, still = _contact_locks(geo, opts, sd, cruns, fyaw, mapped, pitch)
        ref_of = _place_contacts(geo, sd, cruns, locks, pitch, pos, R)
        # swing phases: from the lift-off pivot to the touch-down pivot
        _place_swings(geo, opts, sd, c, airborne, ref_of, still, fyaw, mapped, pitch, lift_all, pos, R)
        feet_pos[sd], feet_R[sd] = pos, R
        phases[sd] = [(int(a), int(b)) for a, b in cruns]
    return feet_pos, feet_R, phases

