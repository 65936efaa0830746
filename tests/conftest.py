import os

import pytest
import torch

import bezlab


@pytest.fixture(scope="session", autouse=True)
def _one_torch_thread():
    # MuJoCo's batch threads and torch's would compete for the 2 cores
    torch.set_num_threads(1)


@pytest.fixture
def seed() -> int:
    """The seed of the tests whose margins were measured over seeds: BEZLAB_TEST_SEED=3 pytest ...
    reruns them on another (their comments give the seeds measured)."""
    return int(os.environ.get("BEZLAB_TEST_SEED", "0"))


@pytest.fixture
def walk_env():
    return bezlab.make_env("walk", 4, seed=0)
