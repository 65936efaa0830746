"""bezlab: Bez, the RoboCup KidSize humanoid, learning soccer skills in MuJoCo on TorchRL."""

from bezlab.envs.factory import make_env

__all__ = ["make_env"]
__version__ = "0.1.0"
