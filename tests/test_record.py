"""Reference clips recorded from a policy in the physics, and their open-loop playback."""

import numpy as np

from bezlab import policies
from bezlab.evaluation.record import flight_phases, playback, playback_arrays, record
from bezlab.motion.clip import load_clip


def test_flight_phases_counts_runs_of_steps_in_the_air():
    assert flight_phases([0, 1, 1, 0, 0, 1, 0, 1]) == 3
    assert flight_phases([1, 1, 0]) == 1
    assert flight_phases([0, 0]) == 0 and flight_phases([]) == 0


def test_a_recorded_walk_plays_back_through_the_physics_as_recorded(tmp_path):
    path, proof = record(str(policies.path("walk")), tmp_path / "walk_rec", robots=2, seconds=1.5, min_flights=0)
    clip = load_clip(path)
    assert clip.meta["made_by"].startswith("recorded") and clip.meta["profile"] == "robot=bez sim=default"
    arrays = playback_arrays(path)
    assert arrays["servo_target"].shape == (clip.num_frames - 1, 18)
    # open loop from the stored start state, the same targets give the same motion
    assert proof["joint_error_max"] < 1e-6 and not proof["fell"]
    # it walked (toward its goal, which may lie off to the side: the shipped walk trains on 80 % random goals)
    assert np.linalg.norm(clip.root_pos[-1, :2] - clip.root_pos[0, :2]) > 0.2
    # a perturbed start is a different physics run: the check is not comparing the clip with itself
    arrays["start_qvel"][6:] += 0.5
    np.savez(tmp_path / "perturbed.npz", **{**dict(np.load(path)), **arrays})
    assert playback(tmp_path / "perturbed.npz")["joint_error_max"] > 1e-3


def recorded_builtin_clips():
    from bezlab.motion.clip import available_clips, data_dir

    return [c for c in available_clips() if "servo_target" in np.load(data_dir() / f"{c}.npz")]


def test_the_built_in_recorded_clips_hold_up_when_played_back():
    names = recorded_builtin_clips()
    assert {"hop", "hop_thesis_pd", "kick"} <= set(names)  # the AMP jumps' references and a kick
    from bezlab.envs.factory import compose_config

    for name in names:
        clip = load_clip(name)
        robot = compose_config("env", clip.meta["overrides"]).robot
        load_clip(name, check=True, robot=robot, profile=clip.meta["profile"])  # valid in its own physics
        proof = playback(name)
        assert not proof["fell"] and proof["joint_error_max"] < 1e-6, (name, proof)
        assert clip.meta["playback"]["flights"] == proof["flights"]  # what its meta claims holds
        if clip.meta["task"] == "jump":
            assert proof["flights"] >= 6 and proof["rise_m"] > 0.003, (name, proof)  # it flies, lands, stays up
        if clip.meta["task"] == "kick":
            assert proof["ball_travel_m"] > 0.5, (name, proof)  # the ball went


def test_a_recorded_clip_is_judged_as_physics_and_a_kinematic_one_as_kinematics():
    from bezlab.motion.validate import Tolerances, recorded_tolerances, validate_clip

    clip = load_clip("jump")  # made by hand, not recorded: the kinematic checks apply
    assert "recorded_in" not in clip.meta and validate_clip(clip) == []
    from bezlab.motion.clip import MotionClip

    sunk = MotionClip(fps=clip.fps, root_pos=clip.root_pos - [0, 0, 0.008], root_quat=clip.root_quat,
                      joint_pos=clip.joint_pos, name="sunk")  # every sole corner 8 mm into the floor
    assert any(p.check == "floor_penetration" for p in validate_clip(sunk))
    sunk.meta["recorded_in"] = "robot=bez sim=default"  # the contact solver made that depth
    assert validate_clip(sunk) == [] and not recorded_tolerances().check_contacts
    assert validate_clip(sunk, tol=Tolerances())  # asked for kinematic tolerances, it still fails


def test_the_thesis_physics_hop_is_refused_for_the_default_servos():
    import pytest

    with pytest.raises(ValueError, match="servo_speed"):  # its joints move up to 2.7x an MX-28's speed
        load_clip("hop_thesis_pd", check=True)


def test_bezlab_record_refuses_an_attempt_without_the_flights_asked_for(tmp_path):
    import pytest

    from bezlab.cli import record_main

    # 60 control steps cannot hold 100 flight phases (the shipped walk has a few brief ones)
    with pytest.raises(SystemExit, match="does not hold up when played back"):
        record_main(["policy=walk", f"out={tmp_path / 'w.npz'}", "robots=2", "seconds=0.5", "min_flights=100"])
    assert not (tmp_path / "w.npz").exists()
