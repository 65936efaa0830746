"""The physics engine behind BezEnv, chosen by `sim.backend`: `c` (MuJoCo's C engine over
`mujoco.batch`, BezSim) or `warp` (MuJoCo Warp, WarpSim, the optional `gpu` extra). Both give the
same interface; this is the one place that picks (sim_warp imports sim, so sim cannot)."""

from __future__ import annotations

from collections.abc import Mapping

from bezlab.envs.sim import BACKENDS, BezSim
from bezlab.envs.terms.registry import config_number


def make_sim(model, sim: Mapping, num_envs: int):
    """The simulator `sim.backend` names over `model`: BezSim (c) or WarpSim (warp)."""
    backend = sim.get("backend", "c")
    if backend not in BACKENDS:
        raise ValueError(f"sim.backend must be one of {list(BACKENDS)}, got {backend!r}")
    substeps = config_number(sim["substeps"], "sim.substeps", int)
    if backend == "c":
        return BezSim(model, num_envs, substeps, config_number(sim.get("nthread", 0), "sim.nthread", int))
    from bezlab.envs.sim_warp import WarpSim  # optional: mujoco_warp is the `gpu` extra

    return WarpSim(model, num_envs, substeps)
