"""Retarget human motion capture onto Bez (`retarget`; the command line is `bezlab-retarget
source=<clip> format=deepmimic|bvh out=clip.npz`, run by `bezlab.motion.retarget.cli`).

The path from a human clip to a robot clip that `bezlab.motion.validate` accepts:

1. Read the clip (`bezlab.motion.retarget.sources`: DeepMimic JSON or BVH) into key points: pelvis, hips,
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
   otherwise damped least squares on MuJoCo Jacobians (`mujoco.mj_jacBody`), each joint kept within
   `max_ik_step` of the previous frame (no jump to another branch of the IK: a flip), the legs then
   low-passed like the targets. Feet in contact are polished onto their locks exactly by
   `bezlab.motion.ik.LegIK`, whose solutions are unwrapped to the turn nearest the previous frame
   and kept only where they stay continuous (judged on that leg's joints; a solution on the
   reversed knee is retried from the previous frame's leg), against the low-passed torso lowered
   where a foot in contact is out of its leg's reach.
6. Flight: while neither foot touches, the whole-body centre of mass is put on the least-squares
   parabola (acceleration exactly -g) through the retargeted one, the correction blending in and
   out over `flight_blend` s of the neighbouring contact phases (`LegIK.solve_com`, feet kept on
   their targets); all flights at once, a stance shorter than two blends joined by one quintic
   from one flight's correction to the next. Where a foot is on the floor the COM's height is kept
   from falling faster than gravity (the floor cannot pull): near flights by the least change of
   the targets, elsewhere (a kicking leg swung down) by lowering the COM, the stance foot held.
7. Limits: joints are clamped to their ranges; while a joint exceeds its servo's no-load speed
   (or the validator's acceleration bound) the clip is rebuilt (`max_rounds`, the best one kept):
   without flight, slower as a whole (`time_stretch`, uniform); with flight, first with shorter
   strides (`horizontal`, down to `min_horizontal`: gravity does not mind, so the flights keep
   their height), then smaller (`amplitude`,
   down to `min_amplitude`; joint speeds go about as sqrt(amplitude) at the Froude rate) and with a
   stronger low-pass near the flights, where time must keep the Froude rate (a slowed flight is
   no longer ballistic), while the parts more than `flight_window` s of human time away from a
   flight are slowed locally as needed. The rounds are capped (`max_time_stretch`, `max_rounds`,
   `max_duration`, `max_seconds`); a clip still too fast at the caps is refused (`RetargetError`)
   naming the joint, the frame and the speed or acceleration it needed, and the robot profile.
8. A `MotionClip` (fps `fps`) checked by `validate_clip`; every problem is printed, and `out=` is
   written only if there are none (or with `force=true`).
"""

from __future__ import annotations

import math
import sys
import time
from dataclasses import dataclass, field, replace

import numpy as np

from bezlab.motion.clip import MotionClip
from bezlab.motion.kinematics import bez_model
from bezlab.motion.retarget import sources as S

# One pass (steps 3 to 7) is in `build`, its foot targets in `feet`; Bez's geometry, the human
# analysis (steps 1 and 2) and the human-to-robot timeline in `human`; the options in `options`.
# Their public names are re-exported here, where callers look for them. The command line,
# bezlab-retarget, is `bezlab.motion.retarget.cli` (its key=value arguments read by bezlab.cli).
from bezlab.motion.retarget.build import build_clip
from bezlab.motion.retarget.geometry import dilate, gaussian_filter, runs, smoothstep
from bezlab.motion.retarget.human import (  # noqa: F401 (BezGeometry: re-exported)
    BezGeometry,
    HumanAnalysis,
    robot_timeline,
    analyse_human,
    bez_geometry,
)
from bezlab.motion.retarget.ik import make_ik, mink_available  # noqa: F401 (mink_available: public)
from bezlab.motion.retarget.options import RetargetOptions
from bezlab.motion.validate import (Tolerances, acceleration_bounds, profile_name, servo_speed_limits,
                                    validate_clip)
from bezlab.robot import constants as C


@dataclass
class Retargeted:
    clip: MotionClip
    problems: list
    info: dict = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return not self.problems


# ----------------------------------------------------------------------------- rounds
class RetargetError(ValueError):
    """A human clip that cannot become a clip Bez can perform (bezlab-retarget refuses it); `clip`
    is the best attempt, for reports of what it would have been."""

    def __init__(self, message: str, clip: MotionClip | None = None):
        super().__init__(message)
        self.clip = clip


def _over_budget(opts: RetargetOptions, warp: np.ndarray, clip: MotionClip, started: float) -> str | None:
    """Why the automatic rounds must stop, if they must: clip length or wall time (the time
    stretch is clamped to its cap as it grows, and the rounds end when no knob can move)."""
    if clip.duration > opts.max_duration:
        return f"it would last {clip.duration:.0f} s, over max_duration {opts.max_duration:g} s"
    if time.monotonic() - started > opts.max_seconds:
        return f"the rounds took over max_seconds {opts.max_seconds:g} s"
    return None


@dataclass(frozen=True)
class Bounds:
    """What the rounds aim under: per-joint servo speed (rad/s) and acceleration (rad/s^2) of a
    robot profile (the validator's, `bezlab.motion.validate`), and the profile's name for messages."""

    speed: np.ndarray
    acc: np.ndarray
    profile: str

    @classmethod
    def of(cls, tol: Tolerances, robot=None, profile: str | None = None) -> "Bounds":
        """The bounds of `robot` (a robot config; None: the default MX-28/AX-12 servos)."""
        acc = np.full(C.NUM_JOINTS, tol.max_joint_acc) if robot is None else acceleration_bounds(robot)
        label = profile_name(robot, profile) if robot is not None else (profile or "default MX-28/AX-12")
        return cls(servo_speed_limits(tol.speed_margin, robot), acc, label)


def _worst_joint(clip: MotionClip, bounds: Bounds, tol: Tolerances) -> str:
    """The joint, frame and speed (or acceleration, whichever is further over its bound) that most
    exceed the profile's limits in `clip`, and whether it is a flip."""
    q = clip.joint_pos
    v = np.pad(np.abs(np.diff(q, axis=0)) * clip.fps, ((0, 1), (0, 0)))
    acc = np.pad(np.abs(np.diff(q, n=2, axis=0)) * clip.fps ** 2, ((1, 1), (0, 0)))
    fv, jv = np.unravel_index(int(np.argmax(v / bounds.speed)), v.shape)
    fa, ja = np.unravel_index(int(np.argmax(acc / bounds.acc)), acc.shape)
    where = lambda f: f"at frame {f} (t={f / clip.fps:.3f} s)"  # noqa: E731
    if v[fv, jv] / bounds.speed[jv] >= acc[fa, ja] / bounds.acc[ja]:
        f, j = fv, jv
        what = (f"at its fastest, {C.JOINT_NAMES[j]} needs {v[f, j]:.1f} rad/s {where(f)}, {v[f, j] / bounds.speed[j]:.1f}x "
                f"its limit of {bounds.speed[j]:.2f} rad/s in the {bounds.profile} profile")
    else:
        f, j = fa, ja
        what = (f"at its hardest, {C.JOINT_NAMES[j]} needs {acc[f, j]:.0f} rad/s^2 {where(f)}, "
                f"{acc[f, j] / bounds.acc[j]:.1f}x its bound of {bounds.acc[j]:.0f} rad/s^2 in the {bounds.profile} profile")
    jump = abs(float(q[min(f + 1, len(q) - 1), j] - q[f, j]))
    what += f" ({jump:.2f} rad in one frame)"
    if jump > tol.max_frame_jump:  # no slowing removes a jump between two frames
        what += f"; that is a flip (over the {tol.max_frame_jump:g} rad continuity bound), which no slowing removes"
    return what


def _frame_ratios(clip: MotionClip, bounds: Bounds) -> tuple[np.ndarray, np.ndarray]:
    """Per frame: the largest joint speed over its servo limit, and acceleration over the bound."""
    q = clip.joint_pos
    mean_v = np.abs(np.diff(q, axis=0)) * clip.fps
    v = np.maximum(np.abs(clip.joint_vel), np.maximum(np.pad(mean_v, ((0, 1), (0, 0))), np.pad(mean_v, ((1, 0), (0, 0)))))
    acc = np.zeros_like(q)
    if len(q) > 2:
        acc[1:-1] = np.abs(np.diff(q, n=2, axis=0)) * clip.fps ** 2
    return (v / bounds.speed).max(axis=1), (acc / bounds.acc).max(axis=1)


def _stretch_cap(opts: RetargetOptions) -> float:
    """The most the rounds may slow a clip: `max_time_stretch`, or the stretch asked for if larger."""
    return max(opts.max_time_stretch, 1.0 if opts.time_stretch is None else float(opts.time_stretch))


def _capped(opts: RetargetOptions, amp: float, warp: np.ndarray, has_flight: bool) -> str:
    """Which caps the automatic rounds reached (or why no knob helps any more), in words."""
    cap = _stretch_cap(opts)
    if warp.max() >= cap - 1e-9:
        parts = [f"slowed to the max_time_stretch cap of {cap:g}x"]
    else:
        parts = [f"slowed {warp.max():.2f}x where it may be slowed"]
    if has_flight:
        parts.append(f"flights and {opts.flight_window:g} s around them kept at the Froude rate (a slowed flight "
                     f"is not ballistic) with amplitude {amp:.3f} (min_amplitude {opts.min_amplitude:g}) and the "
                     f"low-pass at {opts.max_smooth:g} s (max_smooth)")
    return "it is still too fast at the caps of the automatic slow-down: " + "; ".join(parts)


def _speed_near_flights(clip: MotionClip, bounds: Bounds, locked: np.ndarray) -> tuple[float, str, float] | None:
    """The largest joint speed over its servo limit in the frames kept at the Froude rate: the
    ratio, the joint and its speed (rad/s); None without such frames."""
    if not locked.any() or clip.num_frames < 2:
        return None
    v = np.pad(np.abs(np.diff(clip.joint_pos, axis=0)) * clip.fps, ((0, 1), (0, 0)))[locked]
    f, j = np.unravel_index(int(np.argmax(v / bounds.speed)), v.shape)
    return float(v[f, j] / bounds.speed[j]), C.JOINT_NAMES[j], float(v[f, j])


def _flight_note(need: list, bounds: Bounds) -> str:
    """Why slowing cannot help a clip whose flights are too fast for its servos, in words: what the
    first round (Bez's size) and the last needed near the flights; empty when speed was not it."""
    if not need or need[0][1] is None or need[0][1][0] <= 1.0:
        return ""
    (amp0, (r0, j0, v0)), (amp1, last) = need[0], need[-1]
    text = (f"; its flights must keep the Froude rate (a slowed flight is not ballistic), and at Bez's size "
            f"(amplitude {amp0:.2f}) they need {r0:.1f}x the servo speed ({j0} at {v0:.1f} rad/s, "
            f"{bounds.profile} profile)")
    if last is not None and amp1 < amp0 and last[0] > 1.0:
        text += f", still {last[0]:.1f}x ({last[1]}) at amplitude {amp1:.3f}"
    return text


def _narrower(opts: RetargetOptions, has_flight: bool, hor: float) -> bool:
    """Whether a round may still shorten the strides of a clip with flight (`horizontal`, automatic
    unless given): gravity does not mind horizontal scale, so flights keep their height."""
    return has_flight and opts.horizontal is None and hor > opts.min_horizontal + 1e-9


def flight_frames(ha: HumanAnalysis) -> np.ndarray:
    """Human frames in a flight: neither foot touches, between two contacts, or at an end of the
    clip if no longer than the clip's longest such flight (a run's clip ends in the air after its
    last take-off: that flight is made ballistic too, and slowed it was no longer a run; a getup
    that starts with its feet in the air, lying down, is not flying)."""
    air = ~(ha.contact["left"] | ha.contact["right"])
    out = np.zeros_like(air)
    inner = [(a, b) for a, b in runs(air) if a > 0 and b < len(air) - 1]
    longest = max((b - a + 1 for a, b in inner), default=0)
    for a, b in runs(air):
        if (a, b) in inner or b - a + 1 <= longest:
            out[a:b + 1] = True
    return out


def retarget(human: S.HumanMotion, options: RetargetOptions | None = None, name: str | None = None,
             verbose: bool = False, robot=None, profile: str | None = None, **overrides) -> Retargeted:
    """Retarget a HumanMotion onto Bez (see the module docstring); returns the clip, the
    validator's problems and facts about the scaling, contacts and flights. `robot` (a robot
    config, e.g. `conf/robot/thesis_pd.yaml` composed) sets the servo speeds and accelerations the
    rounds aim under and the validator judges by; `profile` names it in messages. RetargetError
    when the automatic rounds reach their caps and the clip is still too fast."""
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
    hor = 1.0 if opts.horizontal is None else float(opts.horizontal)
    stretch0 = 1.0 if opts.time_stretch is None else float(opts.time_stretch)
    warp = np.full(T, stretch0)
    tol = Tolerances()
    bounds = Bounds.of(tol, robot, profile)
    name = name or human.name
    history = []
    flight_need = []  # (amplitude, speed near flights) per round, for a refusal's words
    m = opts.speed_margin
    best = None
    bopts = opts
    started = time.monotonic()
    for rnd in range(opts.max_rounds):
        clip, meta = build_clip(ha, geo, ik, bopts, amp, warp, name, hor)
        rv, ra = _frame_ratios(clip, bounds)
        score = max(float(rv.max()), float(ra.max()))
        # a clip within the bounds is judged by the validator too: the best one is one it accepts
        problems = validate_clip(clip, robot=robot, profile=profile) if score <= 1.0 else None
        rank = (0 if problems == [] else 1, score)
        if best is None or rank < best[0]:
            best = (rank, clip, meta)
        x = robot_timeline(ha, math.sqrt(amp * geo.leg_length / ha.leg_length), warp, opts.fps)
        locked = lock_w[np.clip(np.round(x).astype(int), 0, T - 1)] < 1e-6 if has_flight else np.zeros(len(x), bool)
        if has_flight:
            flight_need.append((amp, _speed_near_flights(clip, bounds, locked)))
        history.append({"amplitude": round(amp, 5), "horizontal": round(hor, 5), "smooth_s": round(bopts.smooth, 4),
                        "time_stretch_max": round(float(warp.max()), 4),
                        "duration_s": round(clip.duration, 4), "speed_ratio": round(float(rv.max()), 4),
                        "acc_ratio": round(float(ra.max()), 4)})
        if verbose:
            print(f"  round {rnd}: amplitude {amp:.4f}, time stretch up to {warp.max():.3f}, {clip.duration:.3f} s: "
                  f"max speed {rv.max():.2f} of the servo limit, max acceleration {ra.max():.2f} of the bound",
                  file=sys.stderr)
        if not opts.auto_limits or problems == []:
            break
        if problems:
            cap = _stretch_cap(opts)
            if not has_flight and opts.time_stretch is None and warp.max() < cap - 1e-9:
                # within the bounds, not valid, and no flight: slower (a kick's centre of mass fell
                # at 2.5 g, a lifting sole slid 0.062 m/s; slowed by k those go as 1/k^2 and 1/k)
                warp = np.minimum(warp * 1.25, cap)
                continue
            if _narrower(opts, has_flight, hor):
                hor = max(opts.min_horizontal, hor * 0.6)
                continue
            if not (has_flight and opts.amplitude is None and amp > opts.min_amplitude):
                break  # within the bounds, and no knob for what the validator says: it says so below
            # within the bounds but not valid (a flight the legs cannot make ballistic, a sole they
            # cannot keep on the floor): the legs reach further on a smaller scale
            amp = max(opts.min_amplitude, amp * 0.8)
            continue
        over = _over_budget(opts, warp, clip, started)
        if over:
            raise RetargetError(f"{name}: {over}; {_worst_joint(best[1], bounds, tol)}"
                                f"{_flight_note(flight_need, bounds)}: refused", best[1])
        before = (amp, bopts.smooth, warp.copy(), hor)
        if has_flight and locked.any() and _narrower(opts, has_flight, hor) and max(rv[locked].max(), ra[locked].max()) > 1.0:
            # near a flight: the strides shorter first (the run's take-off and landing accelerations
            # come from its legs' horizontal sweep), so that its flights keep their height
            hor = max(opts.min_horizontal, hor * 0.6)
        elif has_flight and opts.amplitude is None and locked.any() and amp > opts.min_amplitude:
            rvl = float(rv[locked].max())
            if rvl > 1.0:
                # joint speeds scale about as sqrt(amplitude) at the Froude rate (accelerations
                # hardly change with it: those the low-pass has to handle)
                amp = max(opts.min_amplitude, amp * float(np.clip((m / rvl) ** 2, 0.5, 0.95)))
            ral = float(ra[locked].max())
            if ral > 1.0 and rvl <= 1.0:
                # accelerations near a flight (slowing down is not allowed there): smaller. At the
                # Froude rate they would not change with amplitude if the joints moved in proportion,
                # but the legs' IK does not: a run's take-off at 0.5 needs 0.5x the hip acceleration
                amp = max(opts.min_amplitude, amp * float(np.clip(m / ral, 0.75, 0.9)))
        ral = float(ra[locked].max()) if locked.any() else 0.0
        if (has_flight and ral > 1.0 and bopts.smooth < opts.max_smooth
                and (opts.amplitude is not None or before[0] <= opts.min_amplitude) and hor == before[3]):
            # at the smallest amplitude: low-pass harder (it was the first knob, and raising it made
            # a run's take-off harder: the legs are solved onto their targets after the low-pass)
            bopts = replace(bopts, smooth=min(opts.max_smooth, bopts.smooth * max(1.15, math.sqrt(ral / m))))
        if opts.time_stretch is None:
            need = np.maximum(1.0, np.maximum(rv / m, np.sqrt(ra / m)))
            if has_flight:
                need = np.where(locked, 1.0, need)
            if need.max() > 1.0:
                # back onto human frames, widened and smoothed, then kept at 1 near flights
                hk = np.ones(T)
                np.maximum.at(hk, np.clip(np.round(x).astype(int), 0, T - 1), need)
                hk = gaussian_filter(dilate(hk, int(round(0.05 * ha.fps))), 0.03 * ha.fps)
                if not has_flight:
                    hk = np.full(T, hk.max())
                warp = warp * (1.0 + (np.maximum(hk, 1.0) * 1.03 - 1.0) * (lock_w if has_flight else 1.0))
                # the cap: slower than this is no longer the motion (and a flip is never slow enough)
                warp = np.minimum(warp, _stretch_cap(opts))
        if (amp, bopts.smooth, hor) == (*before[:2], before[3]) and np.array_equal(warp, before[2]):
            # every knob is at its cap (or cannot help) and the clip is still too fast: refused
            raise RetargetError(f"{name}: {_capped(opts, amp, warp, has_flight)}; "
                                f"{_worst_joint(best[1], bounds, tol)}{_flight_note(flight_need, bounds)}: refused",
                                best[1])
    else:  # the rounds ran out: a best within the bounds is judged by the validator below
        if best[0][1] > 1.0:  # every round was too fast: the best of them is still
            raise RetargetError(f"{name}: still too fast after {opts.max_rounds} rounds (max_rounds) of the automatic "
                                f"slow-down; {_worst_joint(best[1], bounds, tol)}{_flight_note(flight_need, bounds)}: "
                                "refused", best[1])
    _, clip, meta = best
    problems = validate_clip(clip, robot=robot, profile=profile)
    info = dict(meta)
    info["rounds"] = history
    info["human"] = {"name": human.name, "fps": human.fps, "frames": human.num_frames,
                     "duration_s": human.duration, "floor_m": ha.floor, **{k: v for k, v in human.meta.items()
                                                                          if isinstance(v, (str, int, float, type(None)))}}
    clip.meta.update({"rounds": history})
    return Retargeted(clip, problems, info)
