"""Retargeting for the thesis's PD drive (robot=thesis_pd): the legs are solved onto every foot
target after their low-pass, swing feet included (before, a swinging sole strayed up to 25 mm from
its target and the PD walk was refused for a sliding sole)."""

from __future__ import annotations

import pytest

from bezlab.motion.retarget import sources as S
from bezlab.motion.retarget.core import RetargetOptions, retarget


def test_the_pd_walk_is_written_with_its_soles_on_or_above_the_floor():
    pytest.importorskip("pybullet_data")
    from bezlab.cli import robot_profile

    res = retarget(S.read_deepmimic("humanoid3d_walk"), RetargetOptions(), robot=robot_profile("thesis_pd", "test"),
                   profile="thesis_pd")
    assert [str(p) for p in res.problems] == []
    corners = res.clip.kinematics().corners(res.clip.qpos())
    assert corners[..., 2].min() > -1e-3               # no sole corner below the floor (validator: 1 mm)
    for k in range(2):                                  # and each swinging foot leaves it (all 4 corners)
        assert corners[:, 4 * k:4 * k + 4, 2].min(axis=1).max() > 0.005
