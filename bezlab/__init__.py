"""bezlab: Bez, the RoboCup KidSize humanoid, learning soccer skills in MuJoCo on TorchRL.

Packages from low to high (a module imports its own layer or lower ones only; tests/test_layers.py
checks it): `robot` < `motion` < `envs` < `curricula` < `nn` < `objectives` < `training` <
`evaluation` < `deploy`, `viz` < the apps (`train`, `cli`, `report`, `compare`, `policies`);
`schema` is importable from any layer. `bezlab.make_env` is `bezlab.envs.factory.make_env`,
imported when first used, so that `import bezlab.robot` or `import bezlab.motion` does not load
TorchRL and the environments.
"""

__all__ = ["make_env"]
__version__ = "0.1.0"


def __getattr__(name: str):
    if name == "make_env":
        from bezlab.envs.factory import make_env

        return make_env
    raise AttributeError(f"module 'bezlab' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted([*globals(), *__all__])
