import pytest
import torch

import bezlab


@pytest.fixture(scope="session", autouse=True)
def _one_torch_thread():
    # MuJoCo's batch threads and torch's would compete for the 2 cores
    torch.set_num_threads(1)


def zero_step(env, td, n=1):
    """Step `n` times with zero action; return the last step's output."""
    for _ in range(n):
        td["action"] = torch.zeros(env.num_envs, 18)
        out = env.step(td)
        td = env.step_mdp(out)
    return out, td


@pytest.fixture
def walk_env():
    return bezlab.make_env("walk", 4, seed=0)
