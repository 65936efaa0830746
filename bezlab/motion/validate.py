"""Is a motion clip physically plausible for Bez? `validate_clip(clip) -> [Problem]`.

Checks (each reports per joint or per corner: the frame, the time and the worst value):
- finite: no NaN/inf in any array (other checks are skipped if there are any);
- joint limits: every joint inside its URDF range (bezlab.robot.constants.JOINT_LIMITS);
- continuity: no joint moves more than `max_frame_jump` between two frames (a flip);
- servo speed: |joint velocity| at most the servo's no-load speed (MX-28 55 rpm on the legs,
  AX-12 59 rpm on arms and head: constants.SERVOS, or those of the `robot` profile given), both
  the stored joint_vel and the mean velocity between consecutive frames (which any true motion
  must reach somewhere in between);
- smoothness: |joint acceleration| (second differences) at most `max_joint_acc` (with `robot`:
  each joint's stall torque over its armature);
- floor penetration: no sole corner below -`penetration_tol`;
- foot slip: a sole corner lower than `contact_height` (the env's contact threshold, 4 mm) in two
  consecutive frames moves at most `slip_speed` horizontally between them;
- unilateral contact: while a foot touches (a corner within `flight_clearance`, 1 mm, of the
  floor), the COM does not fall faster than g (the floor can push, not pull), within
  `flight_acc_tol`;
- ballistic flight: in airborne frames (every corner higher than `flight_clearance`, and the
  same in both neighbour frames), the whole-body centre of mass (forward kinematics with the
  model's masses) accelerates at (0, 0, -g) within `flight_acc_tol` (horizontal too, unless
  `check_horizontal_flight=False`);
- key points: stored key_pos agree with forward kinematics of the clip's model within 1 mm.

`check_clip(clip)` raises ValueError with every message.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from bezlab.robot import constants as C
from bezlab.robot.servo import servo_arrays

if TYPE_CHECKING:  # annotations only: `load_clip(check=True)` in bezlab.motion.clip calls this module
    from bezlab.motion.clip import MotionClip

GRAVITY = 9.81


@dataclass(frozen=True)
class Problem:
    """One failed check: `check` names it, `message` says what, where and by how much."""

    check: str
    message: str
    frame: int | None = None
    joint: str | None = None
    value: float | None = None

    def __str__(self) -> str:
        return f"[{self.check}] {self.message}"


@dataclass(frozen=True)
class Tolerances:
    joint_limit_tol: float = 1e-3       # rad beyond the URDF range
    speed_margin: float = 1.0           # allowed speed = margin * servo no-load speed
    # rad/s^2 (second difference of joint angles): stall torque over the rotor's reflected inertia
    # (MX-28 2.5 N m / 0.005 kg m^2, AX-12 1.5 / 0.003, conf/robot/bez.yaml armature), the fastest
    # a servo can accelerate even with nothing attached
    max_joint_acc: float = 500.0
    penetration_tol: float = 1e-3       # m below the floor
    contact_height: float = 0.004       # m: a corner lower than this must not slide (task contact_height)
    flight_clearance: float = 0.001     # m: a frame is airborne when every corner is higher than this
    slip_speed: float = 0.05            # m/s horizontal speed of a touching corner
    flight_acc_tol: float = 0.5         # m/s^2 on the COM acceleration in flight
    check_horizontal_flight: bool = True
    key_pos_tol: float = 1e-3           # m between stored key points and forward kinematics
    max_frame_jump: float = 0.5         # rad a joint may move between two frames (more: a flip, e.g. an IK
                                        # solution snapping from one limit to the other)
    acc_margin: float = 1.0             # allowed acceleration = margin * the bound (max_joint_acc or the profile's)
    check_contacts: bool = True         # floor penetration, foot slip, unilateral contact, ballistic flight


def recorded_tolerances() -> Tolerances:
    """Tolerances for a clip recorded in the physics (its meta names `recorded_in`): the simulator
    made its contacts, so penetration and slip are the contact solver's (soft contacts let a loaded
    sole corner sink ~12 mm on landing, which the kinematic checks then also read as sliding) and
    so are its flights (a touch shorter than a frame, between two 60 Hz frames, is invisible to the
    frames' ballistic check, not to the physics), and
    impacts back-drive joints past their no-load speed (up to 1.5x) and their own acceleration
    bound (up to 4x); MuJoCo's joint limits are soft, so a loaded joint passes one by up to 0.02
    rad. Non-finite values, joint limits, continuity, speeds and key points are judged as usual."""
    return Tolerances(joint_limit_tol=0.02, speed_margin=1.5, acc_margin=4.0, check_contacts=False)


def servo_speed_limits(margin: float = 1.0, robot=None) -> np.ndarray:
    """No-load speed (rad/s) of each joint's servo, JOINT_NAMES order: the default MX-28/AX-12,
    or those of a robot config (`robot.servo` groups, speed_scale included; inf for a drive
    without a torque-speed line, robot=thesis_pd)."""
    if robot is not None:
        p = servo_arrays(robot["servo"])
        with np.errstate(divide="ignore"):
            return margin * np.where(p["back_emf"] > 0, p["stall"] / p["back_emf"], np.inf)
    group = {n: g for g, names in C.ACTUATOR_GROUPS.items() for n in names}
    return np.array([margin * C.SERVOS[C.GROUP_SERVO[group[n]]]["no_load_speed"] for n in C.JOINT_NAMES])


def acceleration_bounds(robot) -> np.ndarray:
    """rad/s^2 per joint: stall torque over the reflected rotor inertia of a robot config."""
    p = servo_arrays(robot["servo"])
    return p["stall"] / np.maximum(p["armature"], 1e-9)


def profile_name(robot, profile: str | None = None) -> str:
    """How messages name a robot profile: `profile` (e.g. "thesis_pd") and its servo models."""
    models = "/".join(sorted({str(dict(g).get("model", "")) for g in dict(robot["servo"]).values()})) + " servos"
    return f"robot={profile} ({models})" if profile else models


def _servo_name(joint: str) -> str:
    group = next(g for g, names in C.ACTUATOR_GROUPS.items() if joint in names)
    return {"mx28": "MX-28", "ax12": "AX-12"}[C.GROUP_SERVO[group]]


def _where(clip: MotionClip, frame: int) -> str:
    return f"frame {frame} (t={frame / clip.fps:.3f} s)"


def _per_column(check, clip, excess: np.ndarray, values: np.ndarray, names, describe) -> list[Problem]:
    """One Problem per column with any excess > 0: count, first and worst frame."""
    out = []
    for c in np.flatnonzero((excess > 0).any(axis=0)):
        frames = np.flatnonzero(excess[:, c] > 0)
        worst = int(frames[np.argmax(excess[frames, c])])
        msg = describe(names[c], worst, values[worst, c])
        msg += f" ({len(frames)} frame{'s' if len(frames) > 1 else ''}, first {_where(clip, int(frames[0]))})"
        out.append(Problem(check, msg, worst, names[c], float(values[worst, c])))
    return out


def _contact_problems(clip: MotionClip, tol: Tolerances, kin, qpos: np.ndarray) -> list[Problem]:
    """Floor penetration, foot slip, a floor that pulls, and flights that are not ballistic."""
    problems: list[Problem] = []
    corners = kin.corners(qpos)  # [T, 8, 3]
    z = corners[..., 2]
    names = C.FOOT_CORNER_SITES
    problems += _per_column(
        "floor_penetration", clip, -tol.penetration_tol - z, z, names,
        lambda n, f, v: f"sole corner {n} is {-v * 1000:.1f} mm below the floor at {_where(clip, f)} "
                        f"(tolerance {tol.penetration_tol * 1000:.1f} mm)")

    touching = z < tol.contact_height
    both = touching[:-1] & touching[1:]
    hspeed = np.linalg.norm(np.diff(corners[..., :2], axis=0), axis=-1) * clip.fps  # [T-1, 8]
    slip = np.where(both, hspeed, 0.0)
    problems += _per_column(
        "foot_slip", clip, slip - tol.slip_speed, slip, names,
        lambda n, f, v: f"sole corner {n} touches the floor and slides at {v:.3f} m/s between "
                        f"{_where(clip, f)} and the next frame (tolerance {tol.slip_speed:.3f} m/s)")

    airborne = (z > tol.flight_clearance).all(axis=1)
    if len(qpos) >= 3:
        com = kin.com(qpos)
        com_acc = np.zeros_like(com)
        com_acc[1:-1] = (com[2:] - 2 * com[1:-1] + com[:-2]) * clip.fps * clip.fps
        contact = ~airborne
        contact[[0, -1]] = False
        pulled = np.flatnonzero(contact & (com_acc[:, 2] < -GRAVITY - tol.flight_acc_tol))
        if len(pulled):
            w = int(pulled[np.argmin(com_acc[pulled, 2])])
            problems.append(Problem(
                "unilateral_contact",
                f"a foot touches the floor at {_where(clip, w)} but the centre of mass accelerates "
                f"downwards at {-com_acc[w, 2]:.2f} m/s^2, faster than gravity: the floor would have to "
                f"pull ({len(pulled)} frames)", w, None, float(com_acc[w, 2])))
        inner = airborne[1:-1] & airborne[:-2] & airborne[2:]
        frames = np.flatnonzero(inner) + 1
        if len(frames):
            acc = com_acc[frames]
            expected = np.array([0.0, 0.0, -GRAVITY])
            axes = [2] + ([0, 1] if tol.check_horizontal_flight else [])
            for a in axes:
                err = np.abs(acc[:, a] - expected[a])
                if (err > tol.flight_acc_tol).any():
                    bad = np.flatnonzero(err > tol.flight_acc_tol)
                    w = int(bad[np.argmax(err[bad])])
                    axis = "xyz"[a]
                    problems.append(Problem(
                        "ballistic_flight",
                        f"no foot touches the floor at {_where(clip, int(frames[w]))} but the centre of "
                        f"mass accelerates at {acc[w, a]:.2f} m/s^2 along {axis} (ballistic: "
                        f"{expected[a]:.2f} +- {tol.flight_acc_tol:.2f}); {len(bad)} airborne frames "
                        "are off", int(frames[w]), None, float(acc[w, a])))
    return problems


def validate_clip(clip: MotionClip, tol: Tolerances | None = None, robot=None, profile: str | None = None,
                  **overrides) -> list[Problem]:
    """Every failed plausibility check of `clip`; an empty list means it passed.
    Tolerances are `Tolerances` fields, given as an object or as keywords. With `robot` (a robot
    config, e.g. the training run's `cfg.robot`), the servo-speed and acceleration bounds are
    that profile's, so a clip can pass for `robot=thesis_pd` and fail for the default servos;
    `profile` names it in the messages."""
    tol = tol or (recorded_tolerances() if clip.meta.get("recorded_in") else Tolerances())
    if overrides:
        tol = Tolerances(**{**tol.__dict__, **overrides})
    problems: list[Problem] = []
    J = C.JOINT_NAMES
    fps = clip.fps

    # ---------------------------------------------------------------- finite values
    for field in ("root_pos", "root_quat", "joint_pos", "joint_vel", "root_lin_vel", "root_ang_vel", "key_pos"):
        arr = getattr(clip, field)
        bad = ~np.isfinite(arr.reshape(len(arr), -1))
        if bad.any():
            f, col = np.argwhere(bad)[0]
            what = f"joint {J[col]}" if field in ("joint_pos", "joint_vel") else f"component {col}"
            problems.append(Problem("finite", f"{field} is not finite ({arr.reshape(len(arr), -1)[f, col]}) "
                                    f"at {_where(clip, int(f))}, {what}; non-finite values in "
                                    f"{int(bad.any(1).sum())} of {len(arr)} frames", int(f),
                                    J[col] if field in ("joint_pos", "joint_vel") else None))
    if problems:
        return problems  # the physics checks below are meaningless on NaNs

    # ---------------------------------------------------------------- joint limits
    lo = np.array([C.JOINT_LIMITS[n][0] for n in J])
    hi = np.array([C.JOINT_LIMITS[n][1] for n in J])
    q = clip.joint_pos
    excess = np.maximum(lo - tol.joint_limit_tol - q, q - hi - tol.joint_limit_tol)
    problems += _per_column(
        "joint_limits", clip, excess, q, J,
        lambda n, f, v: f"{n} at {v:.4f} rad at {_where(clip, f)} is outside its range "
                        f"[{C.JOINT_LIMITS[n][0]:.4f}, {C.JOINT_LIMITS[n][1]:.4f}]")

    # ---------------------------------------------------------------- continuity
    jump = np.pad(np.abs(np.diff(q, axis=0)), ((0, 1), (0, 0)))
    problems += _per_column(
        "continuity", clip, jump - tol.max_frame_jump, jump, J,
        lambda n, f, v: f"{n} jumps {v:.2f} rad between {_where(clip, f)} and the next frame (a flip; the "
                        f"bound is {tol.max_frame_jump:.2f} rad)")

    # ---------------------------------------------------------------- servo speed
    limit = servo_speed_limits(tol.speed_margin, robot)
    if robot is not None:  # the profile's servos: its name (and models) say which bound this is
        servo = lambda n: f"no-load speed with {profile_name(robot, profile)}"  # noqa: E731
    else:
        servo = lambda n: f"{_servo_name(n)} no-load speed"  # noqa: E731
    mean_vel = np.diff(q, axis=0) * fps
    speed = np.maximum(np.abs(clip.joint_vel), np.pad(np.abs(mean_vel), ((0, 1), (0, 0))))
    problems += _per_column(
        "servo_speed", clip, speed - limit, speed, J,
        lambda n, f, v: f"{n} moves at {v:.2f} rad/s at {_where(clip, f)}; its {servo(n)} "
                        f"is {limit[J.index(n)]:.2f} rad/s")

    # ---------------------------------------------------------------- smoothness
    if len(q) >= 3:
        acc = np.abs(np.diff(q, n=2, axis=0)) * fps * fps
        acc = np.pad(acc, ((1, 1), (0, 0)))
        bound = tol.acc_margin * (np.full(len(J), tol.max_joint_acc) if robot is None else acceleration_bounds(robot))
        problems += _per_column(
            "smoothness", clip, acc - bound, acc, J,
            lambda n, f, v: f"{n} accelerates at {v:.0f} rad/s^2 at {_where(clip, f)}; "
                            f"the bound is {bound[J.index(n)]:.0f} rad/s^2")

    # ---------------------------------------------------------------- contacts and flight
    kin = clip.kinematics()
    qpos = clip.qpos()
    if tol.check_contacts:
        problems += _contact_problems(clip, tol, kin, qpos)

    # ---------------------------------------------------------------- stored key points
    fk = kin.key_points(qpos)
    dev = np.linalg.norm(fk - clip.key_pos, axis=-1).max()
    if dev > tol.key_pos_tol:
        f = int(np.linalg.norm(fk - clip.key_pos, axis=-1).max(axis=1).argmax())
        problems.append(Problem("key_points", f"stored key_pos differ from forward kinematics of the "
                                f"model by {dev * 1000:.1f} mm at {_where(clip, f)}: the clip was made "
                                "for another model; rebuild it with key_pos=None", f, None, float(dev)))
    return problems


def check_clip(clip: MotionClip, tol: Tolerances | None = None, robot=None, profile: str | None = None,
               **overrides) -> MotionClip:
    """Raise ValueError naming every problem of `clip` (for the `robot` profile, if given, named
    `profile`); return the clip if it passes."""
    problems = validate_clip(clip, tol, robot, profile, **overrides)
    if problems:
        where = "" if robot is None else f" with {profile_name(robot, profile)}"
        raise ValueError(f"motion clip {clip.name!r} is not plausible for Bez{where} ({len(problems)} problems):\n"
                         + "\n".join(f"  - {p}" for p in problems))
    return clip


def clip_summary(clip: MotionClip, flight_clearance: float = 0.001) -> dict:
    """Facts about a clip for reports: duration, time in the air, heights, travel, speeds."""
    kin = clip.kinematics()
    qpos = clip.qpos()
    corners = kin.corners(qpos)
    com = kin.com(qpos)
    airborne = (corners[..., 2] > flight_clearance).all(axis=1)
    foot_low = corners[..., 2].reshape(len(corners), 2, 4).min(axis=2)  # lowest corner per foot
    speed = np.abs(clip.joint_vel) / servo_speed_limits()
    acc = np.abs(np.diff(clip.joint_pos, n=2, axis=0)) * clip.fps ** 2 if clip.num_frames > 2 else np.zeros((1, 18))
    r = lambda x, n=4: round(float(x), n)  # noqa: E731
    return {"name": clip.name, "frames": clip.num_frames, "fps": clip.fps, "duration_s": r(clip.duration),
            "airborne_frames": int(airborne.sum()), "airborne_s": r(airborne.sum() / clip.fps),
            "com_start_m": [r(x) for x in com[0]], "com_max_height_m": r(com[:, 2].max()),
            "com_min_height_m": r(com[:, 2].min()),
            "root_travel_m": [r(x) for x in clip.root_pos[-1] - clip.root_pos[0]],
            "root_height_range_m": [r(clip.root_pos[:, 2].min()), r(clip.root_pos[:, 2].max())],
            "max_foot_clearance_m": r(foot_low.max()),
            "max_speed_fraction": r(speed.max(), 3), "max_speed_joint": C.JOINT_NAMES[int(speed.max(axis=0).argmax())],
            "max_joint_acc": r(acc.max(), 1),
            # the largest move of a joint between two frames (a flip shows here: continuity)
            "max_joint_step_rad": r(np.abs(np.diff(clip.joint_pos, axis=0)).max(), 3),
            "max_joint_step_joint": C.JOINT_NAMES[int(np.abs(np.diff(clip.joint_pos, axis=0)).max(axis=0).argmax())]}
