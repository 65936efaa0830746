"""The DeepMimic kick keeps its stance: the stance foot's pivot is undone (a flat lock cannot turn)
and its brief slides are not flights, the trunk stays in the stance hip's yaw range, and the
whole-body IK no longer rolls the torso after the kicking foot (which sank the stance sole 63 mm)."""

from __future__ import annotations

import pytest

from bezlab.motion.retarget import sources as S
from bezlab.motion.retarget.core import RetargetOptions, flight_frames, retarget
from bezlab.motion.retarget.human import analyse_human


@pytest.fixture(scope="module")
def kick():
    pytest.importorskip("pybullet_data")
    return S.read_deepmimic("humanoid3d_kick")


def test_the_kicks_stance_foot_stays_in_contact_without_turning(kick):
    ha = analyse_human(kick, RetargetOptions())
    assert not flight_frames(ha).any()                  # it was 0.18 s of "flight" on a sliding foot
    assert ha.contact["left"].all()
    yaw = ha.foot_yaw["left"]
    assert yaw.max() - yaw.min() < 0.5                  # the human's turned 2.7 rad on it


def test_the_kick_keeps_its_stance_sole_on_the_floor_while_the_foot_rises(kick):
    from bezlab.cli import robot_profile

    res = retarget(kick, RetargetOptions(auto_limits=False, amplitude=1.0), robot=robot_profile("thesis_pd", "test"),
                   profile="thesis_pd")
    kinds = {p.kind if hasattr(p, "kind") else str(p).split("]")[0] for p in res.problems}
    assert not any("floor_penetration" in k or "continuity" in k for k in kinds), kinds
    corners = res.clip.kinematics().corners(res.clip.qpos())
    assert corners[..., 2].min() > -1e-3                # validator's tolerance: 1 mm
    assert corners[:, 4:8, 2].min(axis=1).max() > 0.1   # the kicking (right) sole rises over 100 mm
    assert corners[:, 0:4, 2].min(axis=1).max() < 0.004  # the stance sole stays down
