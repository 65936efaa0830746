"""The physics engine behind BezEnv, chosen by `sim.backend`: `c` (MuJoCo's C engine over
`mujoco.batch`, BezSim) or `warp` (MuJoCo Warp, WarpSim, the optional `gpu` extra). Both give the
same interface; this is the one place that picks (sim_warp imports sim, so sim cannot)."""

from __future__ import annotations

from collections.abc import Mapping

import torch

from bezlab.envs.sim import BACKENDS, BezSim
from bezlab.envs.terms.registry import config_number


def _backend(sim: Mapping) -> str:
    backend = sim.get("backend", "c")
    if backend not in BACKENDS:
        raise ValueError(f"sim.backend must be one of {list(BACKENDS)}, got {backend!r}")
    return backend


def sim_device(sim: Mapping) -> torch.device:
    """Where the backend `sim.backend` keeps its state: the CPU (c), warp's default device (warp)."""
    if _backend(sim) == "c":
        return torch.device("cpu")
    from bezlab.envs.sim_warp import torch_device

    return torch_device()


def resolved(device) -> torch.device:
    """`device` with its index: "cuda" is "cuda:0", as the tensors made there say."""
    device = torch.device(device)
    return torch.device(device.type, 0) if device.type == "cuda" and device.index is None else device


def make_sim(model, sim: Mapping, num_envs: int):
    """The simulator `sim.backend` names over `model`: BezSim (c) or WarpSim (warp)."""
    backend = _backend(sim)
    substeps = config_number(sim["substeps"], "sim.substeps", int)
    if backend == "c":
        return BezSim(model, num_envs, substeps, config_number(sim.get("nthread", 0), "sim.nthread", int))
    from bezlab.envs.sim_warp import WarpSim  # optional: mujoco_warp is the `gpu` extra

    return WarpSim(model, num_envs, substeps)
