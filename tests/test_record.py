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
    path, proof = record(str(policies.path("walk")), tmp_path / "walk_rec", robots=2, seconds=1.0, min_flights=0)
    clip = load_clip(path)
    assert clip.meta["made_by"].startswith("recorded") and clip.meta["profile"] == "robot=bez sim=default"
    arrays = playback_arrays(path)
    assert arrays["servo_target"].shape == (clip.num_frames - 1, 18)
    # open loop from the stored start state, the same targets give the same motion
    assert proof["joint_error_max"] < 1e-6 and not proof["fell"]
    assert clip.root_pos[-1, 0] - clip.root_pos[0, 0] > 0.1   # it walked
    # a perturbed start is a different physics run: the check is not comparing the clip with itself
    arrays["start_qvel"][6:] += 0.5
    np.savez(tmp_path / "perturbed.npz", **{**dict(np.load(path)), **arrays})
    assert playback(tmp_path / "perturbed.npz")["joint_error_max"] > 1e-3
