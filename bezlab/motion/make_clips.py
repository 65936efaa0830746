"""Generate bezlab's built-in reference motions: `python -m bezlab.motion.make_clips [--out DIR]`.

Both clips are designed in task space and solved onto Bez's joints by leg IK (`bezlab.motion.ik`),
so that feet in contact stay exactly locked on the floor, then checked by `validate.check_clip`.

jump: a standing forward hop, 2.13 s. Stand in the ready pose; crouch (COM 22 mm down and
  forward over the front half of the foot, 4 cm behind the toe line; torso leaning 0.1 rad); a
  quick dip and push (the COM's vertical acceleration goes from 0 to -g at take-off, so the floor
  force falls to zero smoothly) while the heels rise about the locked toe line; flight, in which
  the whole-body COM follows the exact ballistic parabola of its take-off velocity while the feet
  lift 5.5 mm, move forward with the COM and pitch back; touch-down on the toe line, the heels
  rolling down; absorb (the push mirrored) and stand up again. Every phase places the torso by
  COM tracking. Bez's 55 rpm leg servos bound the hop: COM take-off speed 0.335 m/s up and
  0.1 m/s forward, 68 ms of flight, the COM 5.7 mm above its take-off height at the apex, 6.8 mm
  forward; knee and ankle reach 0.87 of their no-load speed, joint accelerations 463 rad/s^2.
  Played open loop as servo targets in the default sim it keeps its balance (without leaving
  the floor: the servos lag); the walk played so covers 0.19 of its 0.245 m.
walk: a straight walk from standing to standing, 5.5 s: lower the torso to 0.31 m, shift the
  weight, 8 steps of 35 mm (0.3 s single + 0.1 s double support: 0.0875 m/s, 0.245 m in all),
  stand up. LIPM-style centre-of-mass pattern (a 12 mm lateral sinusoid over the stance foot,
  forward motion at constant speed between a ramp-up and a ramp-down, the COM tracked by IK);
  alternating swing feet (raise 15 mm, move forward only while clear of the floor, set down),
  stance feet locked, arms swinging against the legs. Joints reach 0.84 of their servo speed.
"""

from __future__ import annotations

import argparse
import json
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from bezlab.motion.clip import MotionClip, data_dir
from bezlab.motion.ik import LegIK
from bezlab.motion.kinematics import quat_from_axis_angle, quat_to_mat
from bezlab.motion.validate import check_clip, clip_summary
from bezlab.robot import constants as C

G = 9.81
FPS = 120.0


# ----------------------------------------------------------------------------- trajectories
def hermite5(t, t0, t1, p0, v0, a0, p1, v1, a1):
    """Quintic with given position, velocity and acceleration at t0 and t1 (t clipped)."""
    T = t1 - t0
    s = np.clip(t - t0, 0.0, T)
    d = p1 - p0
    c3 = (20 * d - (8 * v1 + 12 * v0) * T - (3 * a0 - a1) * T * T) / (2 * T ** 3)
    c4 = (-30 * d + (14 * v1 + 16 * v0) * T + (3 * a0 - 2 * a1) * T * T) / (2 * T ** 4)
    c5 = (12 * d - 6 * (v1 + v0) * T + (a1 - a0) * T * T) / (2 * T ** 5)
    return p0 + v0 * s + a0 / 2 * s ** 2 + c3 * s ** 3 + c4 * s ** 4 + c5 * s ** 5


def smoothstep(s):
    s = np.clip(s, 0.0, 1.0)
    return s ** 3 * (10 - 15 * s + 6 * s * s)


class Track:
    """A scalar of time through knots (t, p[, v[, a]]), quintic between knots, held outside."""

    def __init__(self, *knots):
        self.knots = [tuple(k) + (0.0,) * (4 - len(k)) for k in knots]
        ts = [k[0] for k in self.knots]
        if any(b <= a for a, b in zip(ts, ts[1:])):
            raise ValueError(f"knot times must increase: {ts}")

    def __call__(self, t: float) -> float:
        k = self.knots
        if t <= k[0][0]:
            return k[0][1]
        for (t0, p0, v0, a0), (t1, p1, v1, a1) in zip(k, k[1:]):
            if t <= t1:
                return float(hermite5(t, t0, t1, p0, v0, a0, p1, v1, a1))
        return k[-1][1]


def pitch_quat(theta: float) -> np.ndarray:
    """Rotation about +y by theta: positive tilts the x axis down (torso leans forward, or a
    foot's heel rises)."""
    return quat_from_axis_angle([0.0, 1.0, 0.0], theta)


def yaw_quat(psi: float) -> np.ndarray:
    return quat_from_axis_angle([0.0, 0.0, 1.0], psi)


class Feet:
    """Foot body targets from sole points: the toe line (front edge centre) or the sole centre."""

    def __init__(self, model):
        self.toe, self.centre = {}, {}
        for side in ("left", "right"):
            sites = {c: model.site(f"{side}_foot_{c}").id for c in ("fl", "fr", "bl", "br")}
            self.toe[side] = (model.site_pos[sites["fl"]] + model.site_pos[sites["fr"]]) / 2
            self.centre[side] = np.mean([model.site_pos[s] for s in sites.values()], axis=0)

    def from_toe(self, side, toe_world, phi=0.0):
        """Foot pose with its toe line at toe_world and the heel raised by phi about it."""
        q = pitch_quat(phi)
        R = _mat(q)
        return np.asarray(toe_world, float) - R @ self.toe[side], q

    def from_centre(self, side, centre_world, yaw=0.0):
        q = yaw_quat(yaw)
        return np.asarray(centre_world, float) - _mat(q) @ self.centre[side], q


def _mat(q):
    return quat_to_mat(np.asarray(q, float))


def _ready_joints() -> np.ndarray:
    return np.array(C.ready_pose_vector(), dtype=float)


def _stance(ik: LegIK, feet: Feet):
    """Root height and sole positions of the ready pose with both feet flat on the floor."""
    j = _ready_joints()
    root = np.zeros(3)
    out = {}
    for side in ("left", "right"):
        p, _ = ik.foot_pose(side, root, [1, 0, 0, 0], j)
        out[side] = p
    z = -np.mean([out[s][2] for s in out]) - feet.toe["left"][2]  # foot plate flat on z = 0
    toe = {s: out[s] + feet.toe[s] + np.array([0, 0, z]) for s in out}
    centre = {s: out[s] + feet.centre[s] + np.array([0, 0, z]) for s in out}
    for s in toe:
        toe[s][2] = centre[s][2] = 0.0
    return z, toe, centre


def _joint_index(name):
    return C.JOINT_NAMES.index(name)


# ----------------------------------------------------------------------------- jump
@dataclass
class JumpParams:
    """The hop's design. The defaults were tuned (a random search, then rounded) for the longest
    flight that keeps every joint within 0.9 of its servo's no-load speed and 0.95 of the
    acceleration bound of `validate.Tolerances`, with the COM over the front half of the foot so
    that the pose stays balanced; Bez's 55 rpm leg servos are what bound the hop."""
    hold: float = 0.3            # s standing still at the start and the end
    crouch_time: float = 0.6     # s from standing to the crouch bottom
    crouch_depth: float = 0.022  # COM drop from standing to the crouch bottom, m
    forefoot: float = 0.04       # COM this far behind the toe line from the crouch on, m
    lean: float = 0.1            # torso pitch forward in the crouch and the jump, rad
    push_time: float = 0.073     # s from the crouch bottom to take-off (a quick dip and push)
    takeoff_rise: float = 0.005  # COM height at take-off above the crouch bottom, m
    vz_takeoff: float = 0.335    # COM vertical speed at take-off, m/s
    vx_takeoff: float = 0.1      # COM forward speed at take-off, m/s
    heel_time: float = 0.1       # s before take-off the heels start to rise (and after touch-down they are down)
    phi_takeoff: float = 0.1     # heel raise at take-off (foot pitch about the toe line), rad
    omega_takeoff: float = 1.1   # heel raise rate at take-off, rad/s
    toe_lift: float = 0.0055     # peak lift of the toe line in flight, m
    swing_window: tuple = (0.3, 0.7)   # part of the flight in which the feet move forward
    land_time: float = 0.09      # s from touch-down to the landing crouch bottom
    recover_time: float = 0.7    # s from the landing crouch bottom to standing
    shoulder_back: float = 0.0   # arm swing (shoulder pitch) at the crouch bottom, rad
    shoulder_up: float = 0.05    # arm swing at take-off, rad


def make_jump(p: JumpParams | None = None) -> MotionClip:
    """The forward hop (see the module docstring). Every phase places the torso by COM tracking:
    the COM follows a designed path (quintic segments, the floor only pushing: its vertical
    acceleration starts at 0 and ends at -g at take-off, and mirrors that at touch-down), the
    parabola of its take-off velocity in flight; the feet are locked (flat, or pivoting about the
    toe line while the heels are raised) whenever they touch."""
    p = p or JumpParams()
    ik = LegIK()
    feet = Feet(ik.model)
    z_ready, toe0, _ = _stance(ik, feet)
    q_ready = _ready_joints()
    sh = [_joint_index(f"{s}_arm_motor_0") for s in ("left", "right")]
    root0 = np.array([0.0, 0.0, z_ready])
    c_stand = ik.com(root0, [1, 0, 0, 0], q_ready)
    x_toe = toe0["left"][0]

    t_c = p.hold + p.crouch_time           # crouch bottom
    t0 = t_c + p.push_time                 # take-off
    t_h = t0 - p.heel_time                 # heels start to rise
    z_c = c_stand[2] - p.crouch_depth
    z_to = z_c + p.takeoff_rise
    x_c = x_toe - p.forefoot
    # flight: the COM's parabola until it is back at the take-off height
    T_f = 2 * p.vz_takeoff / G
    t1 = t0 + T_f
    D = p.vx_takeoff * T_f                 # feet move with the COM
    t_l = t1 + p.land_time
    t_r = t_l + p.recover_time
    t_total = t_r + p.hold
    x_land = x_c + D + p.vx_takeoff * p.land_time / 2   # forward drift while stopping

    com_z = Track((0, c_stand[2]), (p.hold, c_stand[2]), (t_c, z_c), (t0, z_to, p.vz_takeoff, -G))
    com_x = Track((0, c_stand[0]), (p.hold, c_stand[0]), (t_c, x_c), (t0, x_c + p.vx_takeoff * p.push_time / 2,
                                                                      p.vx_takeoff))
    com_z_l = Track((t1, z_to, -p.vz_takeoff, -G), (t_l, z_c), (t_r, c_stand[2]))
    com_x_l = Track((t1, x_c + p.vx_takeoff * p.push_time / 2 + D, p.vx_takeoff), (t_l, x_land),
                    (t_r, c_stand[0] + D))
    lean = Track((0, 0), (p.hold, 0), (t_c, p.lean), (t_l, p.lean), (t_r, 0))
    phi = Track((0, 0), (t_h, 0), (t0, p.phi_takeoff, p.omega_takeoff))
    phi_fl = Track((t0, p.phi_takeoff, p.omega_takeoff), (t1, p.phi_takeoff, -p.omega_takeoff))
    phi_l = Track((t1, p.phi_takeoff, -p.omega_takeoff), (t1 + p.heel_time, 0))
    shoulder = Track((0, 0), (p.hold, 0), (t_c, p.shoulder_back), (t0, p.shoulder_up), (t1, p.shoulder_up),
                     (t_l, p.shoulder_back / 2), (t_r, 0))
    a, b = p.swing_window

    def state(t):
        """COM target, torso orientation, foot targets, arm angle at time t."""
        if t <= t0:
            com = [com_x(t), 0.0, com_z(t)]
            targets = {s: feet.from_toe(s, toe0[s], phi(t)) for s in toe0}
        elif t < t1:
            tau = t - t0
            c0 = np.array([com_x(t0), 0.0, com_z(t0)])
            com = c0 + np.array([p.vx_takeoff, 0.0, p.vz_takeoff]) * tau + [0, 0, -G / 2 * tau * tau]
            s = tau / T_f
            shift = D * smoothstep((s - a) / (b - a))
            lift = p.toe_lift * np.sin(np.pi * s) ** 2
            targets = {side: feet.from_toe(side, toe0[side] + [shift, 0, lift], phi_fl(t)) for side in toe0}
        else:
            com = [com_x_l(t), 0.0, com_z_l(t)]
            targets = {s: feet.from_toe(s, toe0[s] + [D, 0, 0], phi_l(t)) for s in toe0}
        return np.asarray(com, float), pitch_quat(lean(t)), targets, shoulder(t)

    n = int(round(t_total * FPS)) + 1
    rp, rqs, jp = np.zeros((n, 3)), np.zeros((n, 4)), np.zeros((n, C.NUM_JOINTS))
    q, root = q_ready.copy(), root0.copy()
    for i in range(n):
        com, rq, targets, arm = state(i / FPS)
        q = q.copy()
        q[sh] = arm
        root, q = ik.solve_com(com, rq, q, root, targets, axes=(0, 2))
        rp[i], rqs[i], jp[i] = root, rq, q
    meta = {"generator": "bezlab.motion.make_clips.make_jump", "params": asdict(p),
            "takeoff_time": t0, "touchdown_time": t1, "flight_time": T_f,
            "com_takeoff_velocity": [p.vx_takeoff, 0.0, p.vz_takeoff],
            "com_apex_above_takeoff": p.vz_takeoff ** 2 / (2 * G),
            "com_apex_above_standing": z_to + p.vz_takeoff ** 2 / (2 * G) - float(c_stand[2]),
            "flight_distance": D, "total_distance": D}
    return MotionClip(FPS, rp, rqs, jp, name="jump", meta=meta)


# ----------------------------------------------------------------------------- walk
@dataclass
class WalkParams:
    hold: float = 0.4
    steps: int = 8
    step_length: float = 0.035     # forward distance between consecutive footprints, m
    single_support: float = 0.3    # s per swing
    double_support: float = 0.1    # s between swings
    sway: float = 0.012            # lateral COM amplitude, m
    foot_lift: float = 0.015       # swing foot height, m
    lift_ramp: float = 0.3         # part of the swing spent raising (and lowering) the foot
    swing_window: tuple = (0.12, 0.88)  # part of the swing in which the foot moves forward
    z_walk: float = 0.31           # torso height while walking
    lower_time: float = 0.4        # s to lower to z_walk (and back at the end)
    arm_swing: float = 0.2         # shoulder pitch amplitude, rad


def make_walk(p: WalkParams | None = None) -> MotionClip:
    p = p or WalkParams()
    ik = LegIK()
    feet = Feet(ik.model)
    z_ready, _, centre0 = _stance(ik, feet)
    q_ready = _ready_joints()
    T = p.single_support + p.double_support
    L = p.step_length
    t_low = p.hold + p.lower_time
    t_first = t_low + T              # first swing starts after one step of weight shift
    swings = []                      # (side, t_start, x_from, x_to)
    for k in range(p.steps):
        side = "right" if k % 2 == 0 else "left"
        x_from = 0.0 if k == 0 else (k - 1) * L
        x_to = (k + 1) * L if k < p.steps - 1 else (k - 1) * L + L
        swings.append((side, t_first + k * T, x_from, x_to))
    last = swings[-1]
    t_done = last[1] + p.single_support
    t_up = t_done + T
    t_total = t_up + p.lower_time + p.hold
    mid = [s[1] + p.single_support / 2 for s in swings]
    v = L / T

    def com_x(t):  # constant speed between a ramp-up centred at mid[0] and a ramp-down at mid[-1]
        w = T / 2

        def ramp_integral(c):  # integral of smoothstep((tau - (c - w)) / 2w) up to t
            u = np.clip((t - (c - w)) / (2 * w), 0, 1)
            return 2 * w * (u ** 4 * (2.5 - 3 * u + u * u)) + max(0.0, t - (c + w))
        return v * (ramp_integral(mid[0]) - ramp_integral(mid[-1]))

    def com_y(t):
        amp = p.sway * (smoothstep((t - (mid[0] - T)) / T) - smoothstep((t - mid[-1]) / T))
        return amp * np.cos(np.pi * (t - mid[0]) / T)

    root_z = Track((0, z_ready), (p.hold, z_ready), (t_low, p.z_walk), (t_up, p.z_walk),
                   (t_up + p.lower_time, z_ready))
    sh = {s: _joint_index(f"{s}_arm_motor_0") for s in ("left", "right")}

    def foot_x(side, t):
        x = 0.0
        for s_side, ts, xf, xt in swings:
            if s_side != side:
                continue
            if t >= ts + p.single_support:
                x = xt
            elif t > ts:
                a, b = p.swing_window
                u = (t - ts) / p.single_support
                r = p.lift_ramp
                lift = p.foot_lift * (smoothstep(u / r) - smoothstep((u - 1 + r) / r))
                return xf + (xt - xf) * smoothstep((u - a) / (b - a)), lift
        return x, 0.0

    q = q_ready.copy()
    root = np.array([0, 0, z_ready])
    rq = np.array([1.0, 0, 0, 0])
    c_start = ik.com(root, rq, ik.solve(root, rq, q, {s: feet.from_centre(s, centre0[s]) for s in centre0}))
    n = int(round(t_total * FPS)) + 1
    rp, rqs, jp = np.zeros((n, 3)), np.zeros((n, 4)), np.zeros((n, C.NUM_JOINTS))
    for i in range(n):
        t = i / FPS
        targets = {}
        for s in centre0:
            dx, z = foot_x(s, t)
            targets[s] = feet.from_centre(s, centre0[s] + [dx, 0, z])
        # arms swing against the legs: the left arm forward when the right foot is ahead
        phase = np.sin(np.pi * (t - mid[0]) / T) * (smoothstep((t - (mid[0] - T)) / T) - smoothstep((t - mid[-1]) / T))
        q = q.copy()
        q[sh["left"]] = p.arm_swing * phase
        q[sh["right"]] = -p.arm_swing * phase
        com_target = c_start + [com_x(t), com_y(t), 0.0]
        root = np.array([root[0], root[1], root_z(t)])
        root, q = ik.solve_com(com_target, rq, q, root, targets, axes=(0, 1))
        rp[i], rqs[i], jp[i] = root, rq, q
    meta = {"generator": "bezlab.motion.make_clips.make_walk", "params": asdict(p),
            "speed": v, "distance": float(com_x(t_total))}
    return MotionClip(FPS, rp, rqs, jp, name="walk", meta=meta)


CLIPS = {"jump": make_jump, "walk": make_walk}


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=None, help="output folder (default: bezlab/motion/data)")
    ap.add_argument("--only", nargs="*", default=None, choices=sorted(CLIPS), help="clips to make")
    ap.add_argument("--no-check", action="store_true", help="save even if the validator complains")
    args = ap.parse_args(argv)
    out = args.out or data_dir()
    for name in args.only or sorted(CLIPS):
        clip = CLIPS[name]()
        if not args.no_check:
            check_clip(clip)
        path = clip.save(out / f"{name}.npz")
        print(f"{path}: {json.dumps(clip_summary(clip))}")


if __name__ == "__main__":
    main()
