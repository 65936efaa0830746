"""The DeepMimic run and kick keep their character for the thesis's PD drive (robot=thesis_pd): the
run is written with real flights (both feet off the floor, ballistic) and the kick with its foot
high and its stance sole down; for the default servos the run is refused saying that its flights
must keep the Froude rate. The floor-pushes-only helpers are checked on their own first."""

from __future__ import annotations

import numpy as np
import pytest

from bezlab.motion.retarget import sources as S
from bezlab.motion.retarget.flights import PUSH_MARGIN, _floor_only_pushes, _pushed_from_below
from bezlab.motion.retarget.core import RetargetError, RetargetOptions, retarget
from bezlab.motion.validate import GRAVITY

FPS = 120.0


def _second_difference(z):
    return np.diff(z, n=2) * FPS ** 2


def test_the_com_is_lowered_only_as_far_as_a_floor_that_cannot_pull_needs():
    t = np.arange(40) / FPS
    z = 0.2 - 0.02 * np.exp(-((t - 0.15) / 0.03) ** 2)   # a dip falling at ~2 g
    assert _second_difference(z).min() < -GRAVITY
    out = _pushed_from_below(z, 0, len(z) - 1, FPS)
    assert _second_difference(out).min() >= -GRAVITY + PUSH_MARGIN - 1e-6
    assert np.all(out <= z + 1e-12) and np.isclose(out[0], z[0]) and np.isclose(out[-1], z[-1])


def test_the_projection_keeps_the_airborne_frames_and_pushes_on_the_others():
    z = np.concatenate([np.full(10, 0.2), 0.2 - 0.5 * GRAVITY * 1.5 * (np.arange(1, 11) / FPS) ** 2])
    on = np.ones(len(z), bool)
    on[-3:] = False                                       # airborne: a parabola's frames, kept
    out = _floor_only_pushes(z, on.astype(float), on, FPS)
    assert _second_difference(out)[on[1:-1]].min() >= -GRAVITY + PUSH_MARGIN - 0.05
    assert np.allclose(out[-3:], z[-3:])


@pytest.fixture(scope="module")
def pd():
    pytest.importorskip("pybullet_data")
    from bezlab.cli import robot_profile

    return robot_profile("thesis_pd", "test")


def _lowest_corner_per_foot(clip):
    z = clip.kinematics().corners(clip.qpos())[..., 2]
    return z, z.reshape(len(z), 2, 4).min(axis=2)


def test_the_pd_run_is_written_with_flights_clear_of_the_floor(pd):
    res = retarget(S.read_deepmimic("humanoid3d_run"), RetargetOptions(), robot=pd, profile="thesis_pd")
    assert [str(p) for p in res.problems] == []
    z, low = _lowest_corner_per_foot(res.clip)
    airborne = (z > 0.001).all(axis=1)
    assert airborne.sum() / res.clip.fps >= 0.1          # it was 0.075 s (a 14.9 mm clearance)
    assert low[airborne].min(axis=1).max() > 0.015       # both soles over 15 mm up at once
    assert low.max() > 0.05                               # the highest sole over 50 mm
    assert all(f["ballistic"] for f in res.info["flights"]) and len(res.info["flights"]) >= 2


def test_the_pd_kick_is_written_with_its_foot_high_and_its_stance_sole_down(pd):
    res = retarget(S.read_deepmimic("humanoid3d_kick"), RetargetOptions(), robot=pd, profile="thesis_pd")
    assert [str(p) for p in res.problems] == []
    _, low = _lowest_corner_per_foot(res.clip)
    assert low[:, 1].max() > 0.1                          # the kicking (right) sole rises over 100 mm
    assert low[:, 0].max() < 0.002                        # the stance (left) sole never leaves the floor


def test_the_run_is_refused_for_the_default_servos_naming_its_flights_speed():
    pytest.importorskip("pybullet_data")
    with pytest.raises(RetargetError) as err:
        retarget(S.read_deepmimic("humanoid3d_run"), RetargetOptions())
    msg = str(err.value)
    assert "its flights must keep the Froude rate" in msg and "at Bez's size (amplitude 1.00)" in msg
    assert "MX-28" in msg
