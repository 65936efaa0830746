"""TensorDict-based MuJoCo environments for Bez."""

from bezlab.envs.bez_env import BezEnv
from bezlab.envs.factory import env_config, make_env

__all__ = ["BezEnv", "env_config", "make_env"]
