"""The gait figures of an attempt: shares on both feet and in flight, touchdowns per second."""

import pytest
import torch

import bezlab
from bezlab.evaluation.episodes import run_episodes
from bezlab.evaluation.gait import GaitCounter

UP, DOWN = [-1.0] * 4, [1.0] * 4  # a foot's four sole corners


def contacts(*feet):
    """foot_contact [N, 8] from one (left, right) pair of corner lists per robot."""
    return torch.tensor([left + right for left, right in feet])


def test_a_hand_built_gait_has_its_known_shares_and_touchdowns():
    g = GaitCounter(2)
    live = torch.tensor([True, True])
    # robot 0: both down, right only, neither (flight), both down (two touchdowns);
    # robot 1: one corner of the left foot is enough to be down; it stops being live after step 2
    g.update(contacts((DOWN, DOWN), ([1.0, -1.0, -1.0, -1.0], UP)), live)
    g.update(contacts((UP, DOWN), ([1.0, -1.0, -1.0, -1.0], DOWN)), live)
    g.update(contacts((UP, UP), (UP, UP)), torch.tensor([True, False]))
    g.update(contacts((DOWN, DOWN), (DOWN, DOWN)), torch.tensor([True, False]))
    r = g.result(torch.tensor([4.0, 2.0]), torch.tensor([0.4, 0.2]))
    assert r["double_support"].tolist() == pytest.approx([2 / 4, 1 / 2])
    assert r["flight"].tolist() == pytest.approx([1 / 4, 0.0])
    assert r["flights"].tolist() == [1.0, 0.0]  # robot 0's one flight phase, at step 3
    # robot 0 lands both feet at step 4; robot 1's right foot lands at step 2, its later landing is not live
    assert r["touchdowns_per_s"].tolist() == pytest.approx([2 / 0.4, 1 / 0.2])


def test_a_robot_in_the_air_from_the_first_step_has_begun_a_flight():
    g = GaitCounter(1)
    for _ in range(3):
        g.update(contacts((UP, UP)), torch.tensor([True]))
    r = g.result(torch.tensor([3.0]), torch.tensor([0.3]))
    assert r["flights"].tolist() == [1.0] and r["flight"].tolist() == [1.0]
    assert r["touchdowns_per_s"].tolist() == [0.0] and r["double_support"].tolist() == [0.0]


def test_a_robot_standing_at_zero_action_is_on_both_feet_throughout():
    env = bezlab.make_env("walk", 2, ["task.episode_length_s=1.0"])
    r = run_episodes(env)  # zero actions: the robot stands in its ready pose
    assert not r["fell"].any()
    assert r["double_support"].tolist() == [1.0, 1.0]
    assert r["flight"].tolist() == [0.0, 0.0] and r["touchdowns_per_s"].tolist() == [0.0, 0.0]
