"""Retargeting human clips onto Bez: readers (DeepMimic, BVH), scaling, contacts, flight, the CLI.

The human clips are made here: a DeepMimic-format hop (squat, push, a ballistic flight of known
take-off speed, landing) and a BVH walk (two gait cycles, planar leg IK so that stance feet are
still). If pybullet is installed, its DeepMimic skeleton and clips are checked too.
"""

from __future__ import annotations

import json
import re
import math

import numpy as np
import pytest

from bezlab.motion.clip import MotionClip
from bezlab.motion.make_clips import hermite5
from bezlab.motion.retarget import sources as S
from bezlab.cli import retarget_main as main
from bezlab.motion.retarget.core import RetargetOptions, mink_available, retarget
from bezlab.motion.validate import validate_clip
from bezlab.robot import constants as C

G = 9.81
SK = S.DEEPMIMIC_SKELETON
THIGH, SHANK, SOLE = -SK["knee"][1], -SK["ankle"][1], -SK["toe"][1]   # 0.4215, 0.4099, 0.05


def _qz(angle: float) -> list[float]:
    """Quaternion (w, x, y, z) about z (DeepMimic's lateral axis: + swings a limb forward)."""
    return [math.cos(angle / 2), 0.0, 0.0, math.sin(angle / 2)]


def _smooth(u):
    u = np.clip(u, 0.0, 1.0)
    return u ** 3 * (10 - 15 * u + 6 * u * u)


HOP = dict(fps=60.0, stand=0.3, down=0.5, push=0.25, v0=1.0, land=0.25, up=0.5, squat=0.6, a_to=0.25)


def deepmimic_hop(**kw) -> tuple[dict, dict]:
    """A DeepMimic motion (dict) of a vertical hop and its design facts.

    Legs bend symmetrically (hip +a, knee -2a, ankle +a: the feet stay flat); the root height is
    what keeps the soles on the floor. The push ends at leg angle a_to with the root rising at v0
    and decelerating at g; the root's flight is the exact parabola of v0, T = 2 v0 / g, with the
    legs held (their extension stops at take-off, which the retargeting's low-pass smooths)."""
    p = {**HOP, **kw}
    fps = p["fps"]
    L = THIGH + SHANK

    def height(a):
        return SOLE + THIGH * np.cos(a) + SHANK * np.cos(a)

    # push: root height h(t) from the squat bottom to take-off, quintic in h with (v0, -g) at the end
    h_bot, h_to = height(p["squat"]), height(p["a_to"])
    T_f = 2 * p["v0"] / G
    t1 = p["stand"] + p["down"]
    t2 = t1 + p["push"]
    t3 = t2 + T_f
    t4 = t3 + p["land"]
    t5 = t4 + p["up"]
    t_end = t5 + p["stand"]
    n = int(round(t_end * fps)) + 1
    t = np.arange(n) / fps

    quintic = hermite5

    h = np.empty(n)
    a = np.empty(n)
    air = np.zeros(n, bool)
    for i, ti in enumerate(t):
        if ti <= p["stand"]:
            a[i] = 0.05
            h[i] = height(a[i])
        elif ti <= t1:
            a[i] = 0.05 + (p["squat"] - 0.05) * _smooth((ti - p["stand"]) / p["down"])
            h[i] = height(a[i])
        elif ti <= t2:
            h[i] = quintic(ti, t1, t2, h_bot, 0.0, 0.0, h_to, p["v0"], -G)
            a[i] = math.acos((h[i] - SOLE) / L)
        elif ti < t3:
            tau = ti - t2
            h[i] = h_to + p["v0"] * tau - G / 2 * tau * tau
            a[i] = p["a_to"]  # legs held (the push's extension stops at take-off)
            air[i] = True
        elif ti <= t4:
            h[i] = quintic(ti, t3, t4, h_to, -p["v0"], -G, h_bot, 0.0, 0.0)
            a[i] = math.acos(np.clip((h[i] - SOLE) / L, -1, 1))
        elif ti <= t5:
            a[i] = p["squat"] + (0.05 - p["squat"]) * _smooth((ti - t4) / p["up"])
            h[i] = height(a[i])
        else:
            a[i] = 0.05
            h[i] = height(a[i])
    frames = []
    for i in range(n):
        ai = float(a[i])
        # the ankle stays over the same floor point: the root moves back by the thigh/shank difference
        x = -(THIGH - SHANK) * math.sin(ai)
        arm = 0.6 * math.sin(2 * math.pi * t[i] / t_end)
        leg = _qz(ai) + [-2 * ai] + _qz(ai)
        row = ([1.0 / fps, x, float(h[i]), 0.0] + [1.0, 0, 0, 0] + [1.0, 0, 0, 0] + [1.0, 0, 0, 0]
               + leg + _qz(arm) + [0.3] + leg + _qz(-arm) + [0.3])
        frames.append(row)
    frames[-1][0] = 0.0
    facts = {"takeoff": t2, "touchdown": t3, "flight": T_f, "apex": p["v0"] ** 2 / (2 * G), "air": air, "t": t}
    return {"Loop": "none", "Frames": frames}, facts


def bvh_walk(cycles: int = 2, fps: float = 60.0, speed: float = 0.8, step: float = 0.5) -> str:
    """BVH text (cm, y up, facing +x, CMU joint names) of a planar walk: constant-speed hips,
    stance feet still (two-link leg IK, feet flat), swing feet lifted 6 cm, arms swinging."""
    thigh, shank, ankle_h, hip_h, hip_w = 0.42, 0.41, 0.08, 0.84, 0.09
    T_step = step / speed
    n = int(round(cycles * 2 * T_step * fps)) + 1
    t = np.arange(n) / fps
    hip_x = speed * t
    lines = ["HIERARCHY", "ROOT Hips", "{", "  OFFSET 0 0 0",
             "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"]

    def joint(name, off, ch, children, depth, end=None):
        pad = "  " * depth
        out = [f"{pad}JOINT {name}", f"{pad}{{", f"{pad}  OFFSET {off[0]:.4f} {off[1]:.4f} {off[2]:.4f}",
               f"{pad}  CHANNELS 3 {ch}"]
        for c in children:
            out += c(depth + 1)
        if end is not None:
            out += [f"{pad}  End Site", f"{pad}  {{", f"{pad}    OFFSET {end[0]:.4f} {end[1]:.4f} {end[2]:.4f}", f"{pad}  }}"]
        out.append(f"{pad}}}")
        return out

    cm = 100.0
    rot = "Zrotation Xrotation Yrotation"

    def leg(side, z):
        toe = lambda d: joint(f"{side}ToeBase", (0.13 * cm, -0.06 * cm, 0), rot, [], d, end=(0.05 * cm, 0, 0))  # noqa: E731
        foot = lambda d: joint(f"{side}Foot", (0, -shank * cm, 0), rot, [toe], d)  # noqa: E731
        knee = lambda d: joint(f"{side}Leg", (0, -thigh * cm, 0), rot, [foot], d)  # noqa: E731
        return lambda d: joint(f"{side}UpLeg", (0, 0, z * cm), rot, [knee], d)

    def arm(side, z):
        hand = lambda d: joint(f"{side}Hand", (0, -0.26 * cm, 0), rot, [], d, end=(0, -0.08 * cm, 0))  # noqa: E731
        fore = lambda d: joint(f"{side}ForeArm", (0, -0.28 * cm, 0), rot, [hand], d)  # noqa: E731
        return lambda d: joint(f"{side}Arm", (0, 0.45 * cm, z * cm), rot, [fore], d)

    head = lambda d: joint("Head", (0, 0.1 * cm, 0), rot, [], d, end=(0, 0.15 * cm, 0))  # noqa: E731
    neck = lambda d: joint("Neck", (0, 0.5 * cm, 0), rot, [head], d)  # noqa: E731
    spine = lambda d: joint("Spine", (0, 0.05 * cm, 0), rot, [neck, arm("Left", -0.18), arm("Right", 0.18)], d)  # noqa: E731
    for c in (leg("Left", -hip_w), leg("Right", hip_w), spine):
        lines += c(1)
    lines.append("}")

    # footprints: left at 0, right at step/2 ... each foot lands `step` ahead of the other's print
    def foot_x(k_side, ti):
        """ankle x and height of one foot at time ti; k_side 0 left, 1 right (right starts ahead)."""
        period = 2 * T_step
        phase = (ti / period + (0.5 if k_side else 0.0)) % 1.0
        n_cyc = math.floor(ti / period + (0.5 if k_side else 0.0))
        stance_frac = 0.6
        base = n_cyc * 2 * step - (step if k_side else 0.0)
        if phase < stance_frac:
            return base + step * 0.5, 0.0  # the print under the hips half way through stance
        u = (phase - stance_frac) / (1 - stance_frac)
        return base + step * 0.5 + 2 * step * _smooth(u), 0.06 * math.sin(math.pi * u) ** 2

    rows = []
    for i, ti in enumerate(t):
        vals = [hip_x[i] * cm, hip_h * cm, 0.0, 0.0, 0.0, 0.0]
        legs = {}
        for k_side, side in enumerate(("Left", "Right")):
            fx, lift = foot_x(k_side, ti)
            dx, dy = fx - hip_x[i], -(hip_h - ankle_h - lift)
            d = min(math.hypot(dx, dy), thigh + shank - 1e-6)
            cos_k = (thigh ** 2 + shank ** 2 - d * d) / (2 * thigh * shank)
            knee = -(math.pi - math.acos(np.clip(cos_k, -1, 1)))          # flexion negative
            alpha = math.atan2(dx, -dy)                                   # hip->ankle from straight down, + forward
            beta = math.asin(np.clip(shank * math.sin(-knee) / d, -1, 1))
            hip = alpha + beta
            legs[side] = (math.degrees(hip), math.degrees(knee), math.degrees(-(hip + knee)))
        for side in ("Left", "Right"):
            h_, k_, a_ = legs[side]
            vals += [h_, 0, 0, k_, 0, 0, a_, 0, 0, 0, 0, 0]          # UpLeg, Leg, Foot, ToeBase
        sw = 20 * math.sin(2 * math.pi * ti / (2 * T_step))
        vals += [0, 0, 0, 0, 0, 0, 0, 0, 0]                           # Spine, Neck, Head
        vals += [sw, 0, 0, 20, 0, 0, 0, 0, 0, -sw, 0, 0, 20, 0, 0, 0, 0, 0]  # arms
        rows.append(" ".join(f"{v:.5f}" for v in vals))
    lines += ["MOTION", f"Frames: {n}", f"Frame Time: {1 / fps:.6f}"] + rows
    return "\n".join(lines) + "\n"


# ----------------------------------------------------------------------------- readers
def test_deepmimic_reader_key_points_match_the_skeleton():
    data, _ = deepmimic_hop()
    h = S.parse_deepmimic(data, name="hop")
    assert h.fps == pytest.approx(60.0)
    assert set(S.REQUIRED_POINTS) <= set(h.points)
    # z up: the soles are on the floor while standing, the head above the pelvis
    sole = np.minimum(h["left_toe"][:, 2], h["left_heel"][:, 2])
    assert abs(sole[0]) < 1e-9 and h["head"][0, 2] > h["pelvis"][0, 2] + 0.4
    assert h["left_hip"][0, 1] > 0 > h["right_hip"][0, 1]        # left is +y
    assert h["left_toe"][0, 0] > h["left_heel"][0, 0]            # facing +x
    thigh = np.linalg.norm(h["left_hip"] - h["left_knee"], axis=1)
    assert np.allclose(thigh, THIGH)


def test_bvh_reader_units_axes_and_names():
    h = S.parse_bvh(bvh_walk(cycles=1), name="walk")
    assert h.meta["unit"] == "cm" and h.fps == pytest.approx(60.0, rel=1e-4)
    assert np.allclose(np.linalg.norm(h["left_knee"] - h["left_ankle"], axis=1), 0.41, atol=1e-6)
    assert h["left_hip"][0, 1] > 0 > h["right_hip"][0, 1] and h["head"][0, 2] > 1.2
    assert h.has("left_toe") and h.meta["joints"]["left_hand"] == "LeftHand"
    with pytest.raises(ValueError, match="BVH joints for"):
        S.parse_bvh(bvh_walk(cycles=1).replace("LeftLeg", "LeftShinBone"))


def test_pybullet_deepmimic_skeleton_and_clips():
    pytest.importorskip("pybullet_data")
    sk = S.deepmimic_skeleton_from_urdf()
    for k, v in sk.items():
        assert np.allclose(v, SK[k], atol=1e-6), k
    names = [c.stem for c in S.list_deepmimic_clips()]
    assert {"humanoid3d_jump", "humanoid3d_walk"} <= set(names)
    h = S.read_deepmimic("humanoid3d_walk")
    assert h.meta["format"] == "deepmimic" and h.duration > 1.0


# ----------------------------------------------------------------------------- retargeting
def _planted(clip: MotionClip, phases: dict, tol: float = 2e-4) -> None:
    """In each contact phase the foot touches the floor (a sole corner at z = 0) and the corners
    on the floor stay where they are (a foot may pivot about its toe or heel line)."""
    corners = clip.kinematics().corners(clip.qpos())
    for k, side in enumerate(("left", "right")):
        c = corners[:, 4 * k:4 * k + 4]
        for a, b in phases[side]:
            i0, i1 = int(round(a * clip.fps)), int(round(b * clip.fps))
            for i in range(i0, i1 + 1):
                assert c[i, :, 2].min() < 1e-4, (side, i, c[i, :, 2])
                assert c[i, :, 2].min() > -1e-4
            for i in range(i0, i1):
                down = (c[i, :, 2] < 1e-4) & (c[i + 1, :, 2] < 1e-4)
                if down.any():
                    slide = np.linalg.norm(c[i + 1, down, :2] - c[i, down, :2], axis=1).max()
                    assert slide < tol, (side, i, slide)


def _check_bez(clip: MotionClip):
    assert clip.joint_names == C.JOINT_NAMES
    lo = np.array([C.JOINT_LIMITS[n][0] for n in C.JOINT_NAMES])
    hi = np.array([C.JOINT_LIMITS[n][1] for n in C.JOINT_NAMES])
    assert (clip.joint_pos >= lo - 1e-9).all() and (clip.joint_pos <= hi + 1e-9).all()


@pytest.fixture(scope="module")
def hop():
    data, facts = deepmimic_hop()
    res = retarget(S.parse_deepmimic(data, name="hop"), RetargetOptions())
    return res, facts


def test_hop_retargets_to_a_valid_ballistic_clip(hop):
    res, facts = hop
    assert [str(p) for p in res.problems] == []
    _check_bez(res.clip)
    info = res.info
    # Froude: times scale by the square root of the (effective) length scale near the flight
    assert info["froude_time_scale"] == pytest.approx(math.sqrt(info["effective_scale"]))
    assert info["effective_scale"] == pytest.approx(info["amplitude"] * info["length_scale"])
    assert info["length_scale"] == pytest.approx(0.1975 / (THIGH + SHANK + SOLE), rel=0.02)
    (fl,) = info["flights"]
    # the human flight (contact detection trims a frame or two at each end) at the Froude rate
    assert fl["duration_s"] == pytest.approx(facts["flight"] * info["froude_time_scale"], abs=3 / 120)
    assert fl["apex_above_takeoff_m"] > 0
    kin = res.clip.kinematics()
    airborne = (kin.corners(res.clip.qpos())[..., 2] > 0.001).all(axis=1)
    assert airborne.sum() >= 3
    _planted(res.clip, info["contact_phases"])


def test_bvh_walk_retargets_to_a_valid_clip():
    res = retarget(S.parse_bvh(bvh_walk(), name="walk"), RetargetOptions())
    assert [str(p) for p in res.problems] == []
    _check_bez(res.clip)
    info = res.info
    assert info["flights"] == []
    assert info["froude_time_scale"] == pytest.approx(math.sqrt(info["length_scale"]))
    # no flight: slowed uniformly beyond Froude to fit the servos, by the stated factor
    k = info["time_stretch"]
    assert k >= 1.0 and info["time_scale"] == pytest.approx(k * info["froude_time_scale"])
    assert res.clip.duration == pytest.approx(info["human_duration_s"] * info["time_scale"], abs=1.5 / 120)
    for side in ("left", "right"):
        assert len(info["contact_phases"][side]) >= 2   # steps
    _planted(res.clip, info["contact_phases"])
    assert res.clip.root_pos[-1, 0] - res.clip.root_pos[0, 0] > 0.1   # it walks forward


@pytest.mark.skipif(not mink_available(), reason="mink not installed")
def test_dls_backend_agrees_with_mink():
    data, _ = deepmimic_hop(v0=0.6)
    h = S.parse_deepmimic(data, name="hop")
    opts = RetargetOptions(amplitude=0.2, auto_limits=False, ballistic=False)
    a = retarget(h, opts, backend="mink").clip
    b = retarget(h, opts, backend="dls").clip
    assert np.abs(a.joint_pos - b.joint_pos).max() < 2e-3


def test_cli_writes_only_valid_clips(tmp_path, capsys):
    src = tmp_path / "hop.txt"
    data, _ = deepmimic_hop()
    src.write_text(json.dumps(data))
    out = tmp_path / "hop.npz"
    assert main([f"source={src}", "format=deepmimic", f"out={out}", "name=hop"]) == 0
    clip = MotionClip.load(out)
    assert clip.name == "hop" and validate_clip(clip) == []
    text = capsys.readouterr().out
    assert "validator: no problems" in text
    # a clip that fails (no automatic slow-down) is not written without force=true
    bad = tmp_path / "bad.npz"
    assert main([f"source={src}", f"out={bad}", "no_auto=true", "amplitude=1"]) == 1
    assert not bad.exists()
    assert "not writing" in capsys.readouterr().out
    assert main([f"source={src}", f"out={bad}", "no_auto=true", "amplitude=1", "force=true"]) == 1
    assert bad.exists()
    assert main(["list=true"]) == 0


def test_cli_reads_key_value_arguments_and_names_the_keys(tmp_path, capsys):
    """bezlab-retarget takes key=value like every entry point: --help lists the keys; a flag, an
    unknown key, a bad value or no source is one line naming what is wrong."""
    with pytest.raises(SystemExit) as exit_:
        main(["--help"])
    assert exit_.value.code == 0
    text = capsys.readouterr().out
    assert text.startswith("usage: bezlab-retarget key=value")
    for key in ("source", "format", "out", "force", "list", "fps", "time_stretch", "no_auto", "bvh_scale", "bvh_up"):
        assert re.search(rf"^  {key}\b", text, re.M), key
    for argv, message in [
        (["--list"], "arguments are key=value, got '--list'; options: source, format, out, force, list"),
        (["list=true", "--out=x.npz"], "unknown option '--out'; options: source"),
        (["sauce=walk"], "unknown option 'sauce'; options: source, format"),
        (["source=x.txt", "format=fbx"], "format= must be one of deepmimic, bvh, got 'fbx'"),
        (["source=x.txt", "fps=fast"], "fps= must be a number, got 'fast'"),
        (["source=x.txt", "force=maybe"], "force= must be true or false, got 'maybe'"),
        (["source=x.txt", "bvh_up=x"], "bvh_up= must be one of y, z, got 'x'"),
        ([], "give a source clip: source=<clip file or DeepMimic name> (or list=true)"),
        ([f"source={tmp_path / 'none.bvh'}"], f"No such file or directory: '{tmp_path / 'none.bvh'}'"),
    ]:
        with pytest.raises(SystemExit, match=f"^bezlab-retarget: .*{re.escape(message)}"):
            main(argv)


def test_pybullet_jump_retargets():
    """pybullet's DeepMimic broad jump, judged for the thesis's PD drive (no torque-speed line):
    contacts, the ballistic flight and the joint limits come out clean. (For Bez's 55 rpm servos
    the human's push and landing are too fast even at the smallest automatic amplitude: refused,
    `test_the_slowdown_cap_refuses_fast_naming_joint_frame_speed_and_profile`.)"""
    pytest.importorskip("pybullet_data")
    from bezlab.cli import robot_profile

    res = retarget(S.read_deepmimic("humanoid3d_jump"), RetargetOptions(), robot=robot_profile("thesis_pd", "test"),
                   profile="thesis_pd")
    _check_bez(res.clip)
    (fl,) = res.info["flights"]
    assert fl["duration_s"] > 0.03 and fl["apex_above_takeoff_m"] > 0.001 and fl["ballistic"]
    assert {p.check for p in res.problems} <= {"unilateral_contact"}
    _planted(res.clip, res.info["contact_phases"])


def test_pybullet_walk_retargets_to_a_valid_clip():
    pytest.importorskip("pybullet_data")
    res = retarget(S.read_deepmimic("humanoid3d_walk"), RetargetOptions())
    assert [str(p) for p in res.problems] == []
    _check_bez(res.clip)
    _planted(res.clip, res.info["contact_phases"])
