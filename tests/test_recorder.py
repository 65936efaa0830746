"""The Rerun recorder writes a readable .rrd with the robot, contacts, COM and time series."""

from pathlib import Path

import pytest

import bezlab
from bezlab.viz.recorder import read_entities, record_rollout


@pytest.fixture(scope="module")
def recording(tmp_path_factory):
    env = bezlab.make_env("walk", num_envs=2, seed=0)
    path = tmp_path_factory.mktemp("rec") / "run.rrd"
    return record_rollout(env, None, path, steps=30)


def test_file_and_entities(recording):
    entities = read_entities(recording["path"])
    assert recording["steps"] == 30
    for e in ("world/bez/torso", "world/bez/foot_contacts", "world/bez/com", "world/goal",
              "plots/reward/velocity_forward", "plots/reward/total",
              "plots/joints/left_leg_motor_3/position", "plots/joints/left_leg_motor_3/target",
              "plots/action/left_leg_motor_3", "plots/foot_contacts/left_foot_fl"):
        assert e in entities, e
    assert set(recording["entities"]) <= entities


def test_zero_action_stands(recording):
    assert recording["fell"] is False
    assert isinstance(recording["return"], float)


def test_file_exists(recording):
    path = Path(recording["path"])
    assert path.is_file() and path.stat().st_size > 0
