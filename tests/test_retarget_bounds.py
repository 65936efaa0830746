"""Retargeting that is continuous and bounded, on pybullet's DeepMimic clips: the IK stays on its
branch (no limit-to-limit flips), the automatic slow-down is capped and then refuses naming the
joint, frame, speed and robot profile, the profile decides what is refused, and the sweep over
every clip records its outcomes (issue 13, items 1 and 2)."""

from __future__ import annotations

import re

import numpy as np
import pytest

from bezlab.cli import retarget_main as main
from bezlab.motion.clip import MotionClip
from bezlab.motion.retarget import sources as S
from bezlab.motion.retarget.core import RetargetOptions, retarget
from bezlab.motion.validate import validate_clip
from bezlab.robot import constants as C


def _largest_step(clip: MotionClip) -> tuple[float, str, int]:
    """The largest joint move between two frames: (rad, joint, frame)."""
    d = np.abs(np.diff(clip.joint_pos, axis=0))
    f, j = np.unravel_index(int(d.argmax()), d.shape)
    return float(d[f, j]), C.JOINT_NAMES[j], int(f)


def test_the_ik_stays_on_its_branch_through_a_spinkick():
    """One pass over pybullet's spinkick at full amplitude: before the bounded, warm-started IK a
    hip pitch snapped across its whole range (3.14 rad) in one frame; now no joint moves more than
    the IK's step (0.2 rad) or a contact lock's (0.3 rad) between frames, arms included."""
    pytest.importorskip("pybullet_data")
    from bezlab.motion.retarget.build import build_clip
    from bezlab.motion.retarget.joints import MAX_LOCK_STEP
    from bezlab.motion.retarget.core import analyse_human, bez_geometry, make_ik
    from bezlab.motion.kinematics import bez_model

    opts = RetargetOptions()
    ha = analyse_human(S.read_deepmimic("humanoid3d_spinkick"), opts)
    clip, _ = build_clip(ha, bez_geometry(), make_ik(bez_model(), "auto", opts.ik_iterations), opts, 1.0,
                         np.ones(len(ha.trunk_yaw)), "spinkick")
    step, joint, frame = _largest_step(clip)
    assert step <= max(MAX_LOCK_STEP, 0.35), (joint, frame, step)  # 0.34: an arm, the human's own swing
    assert not [p for p in validate_clip(clip) if p.check == "continuity"]


def test_a_deepmimic_walk_retargets_continuously():
    pytest.importorskip("pybullet_data")
    res = retarget(S.read_deepmimic("humanoid3d_walk"), RetargetOptions())
    step, joint, frame = _largest_step(res.clip)
    assert step < 0.1, (joint, frame, step)
    assert res.ok


def test_the_slowdown_cap_refuses_fast_naming_joint_frame_speed_and_profile(capsys):
    """The human broad jump is too fast for the MX-28 at every amplitude and slow-down the rounds
    may use: refused in seconds, with the joint, the frame and the speed (or acceleration) it needed."""
    pytest.importorskip("pybullet_data")
    import time

    t = time.monotonic()
    assert main(["source=humanoid3d_jump", "format=deepmimic"]) == 1
    assert time.monotonic() - t < 60
    text = capsys.readouterr().out
    # refused at the knobs' caps, or when the rounds (max_rounds) run out: either way still too fast
    assert re.search(r"refused: jump: (it is still too fast at the caps of the automatic slow-down|still too fast "
                     r"after \d+ rounds \(max_rounds\))", text), text
    assert re.search(r"\w+_motor_\d needs [\d.]+ rad/s at frame \d+ \(t=[\d.]+ s\), [\d.]+x its limit of [\d.]+ rad/s "
                     r"in the default MX-28/AX-12 profile", text) or re.search(
        r"\w+_motor_\d needs [\d.]+ rad/s\^2 at frame \d+ \(t=[\d.]+ s\), [\d.]+x its bound of 500 rad/s\^2 "
        r"in the default MX-28/AX-12 profile", text), text
    # the wall-time cap: no round may start after max_seconds
    assert main(["source=humanoid3d_jump", "format=deepmimic", "max_seconds=0"]) == 1
    assert "refused: jump: the rounds took over max_seconds 0 s" in capsys.readouterr().out


def test_a_clip_fine_for_thesis_pd_is_refused_for_the_default_servos(tmp_path, capsys):
    """Human jump speeds need 1.7x the MX-28's no-load speed; the thesis's PD drive has no
    torque-speed line: the same retargeted jump is written for robot=thesis_pd, and the validator
    refuses that clip for the default servos and for robot=bez, naming the profile."""
    pytest.importorskip("pybullet_data")
    from bezlab.cli import robot_profile
    from bezlab.motion.validate import check_clip

    out = tmp_path / "jump_pd.npz"
    assert main(["source=humanoid3d_jump", "format=deepmimic", "robot=thesis_pd", f"out={out}"]) == 0
    assert "validator: no problems for robot=thesis_pd" in capsys.readouterr().out
    clip = MotionClip.load(out)
    thesis, bez = robot_profile("thesis_pd", "test"), robot_profile("bez", "test")
    assert validate_clip(clip, robot=thesis) == []
    with pytest.raises(ValueError, match=r"(?s)with robot=bez \(ax12/mx28 servos\).*\[servo_speed\] \w+_leg_motor_\d moves at"):
        check_clip(clip, robot=bez, profile="bez")
    assert "servo_speed" in {p.check for p in validate_clip(clip)}
    with pytest.raises(SystemExit, match="robot= must be one of bez, thesis_pd, got 'mx64'"):
        main(["source=humanoid3d_jump", "robot=mx64"])


def test_a_clip_no_slowing_can_fix_is_refused_quickly_naming_joint_frame_and_speed(tmp_path, capsys):
    """spinkick's IK snapped a hip pitch across its range in one frame: before the cap, the
    automatic slow-down stretched time without end (72,687x, 1.3 GB, a 15-minute timeout). Now it
    is continuous, and still too fast for the MX-28 at the caps: refused."""
    pytest.importorskip("pybullet_data")
    import time

    t = time.monotonic()
    out = tmp_path / "spinkick.npz"
    assert main(["source=humanoid3d_spinkick", "format=deepmimic", f"out={out}"]) == 1
    assert time.monotonic() - t < 120 and not out.exists()
    text = capsys.readouterr().out
    # refused by the caps, or after the last round by the validator: either names joint, frame, speed
    assert re.search(r"refused: spinkick: .*\w+_motor_\d needs [\d.]+ rad/s(\^2)? at frame \d+", text) or re.search(
        r"validator: \d+ problem\(s\):\n  - \[servo_speed\] \w+_motor_\d moves at [\d.]+ rad/s at frame \d+", text), text
    assert "a flip" not in text and "[continuity]" not in text  # the IK no longer snaps across a range


def test_the_sweep_records_outcome_reason_and_seconds(tmp_path):
    """`python -m bezlab.motion.retarget.sweep` runs each clip in its own bezlab-retarget process;
    here on the walk (written) and the broad jump (refused, with the reason)."""
    pytest.importorskip("pybullet_data")
    from bezlab.motion.retarget.sweep import markdown, retarget_one

    walk, jump = (retarget_one(S.find_deepmimic_clip(c), tmp_path / f"{c}.npz", 120, []) for c in ("walk", "jump"))
    assert walk["outcome"] == "written" and (tmp_path / "walk.npz").exists() and walk["seconds"] < 120
    assert jump["outcome"] == "refused" and "needs" in jump["reason"] and "at frame" in jump["reason"]
    assert jump["airborne_s"] > 0  # the best attempt's facts come with the refusal
    table = markdown([walk, jump])
    assert "| humanoid3d_walk | written |" in table and "| humanoid3d_jump | refused |" in table
