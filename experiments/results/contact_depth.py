"""How deep Bez's soles sink into the floor, standing, in each contact profile:

    .venv/bin/python experiments/results/contact_depth.py --physics none soft_contacts hard_contacts

One robot holds the ready pose (its joint targets at the ready pose) for `--seconds` from a
standing start, in each robot/sim profile and each held-out physics profile (conf/physics/); the
table gives the floor's contact time constant and how far below the floor the eight sole corners
sit at the end. docs/physics.md uses it to tell a deep floor (a swing foot that catches) from a
slow one (a contact that takes longer to push back).
"""

from __future__ import annotations

import argparse

import mujoco

from bezlab.envs.factory import make_env
from bezlab.evaluation.transfer import physics_overrides

PROFILES = {"robot=bez sim=default": ["robot=bez"], "robot=thesis_pd sim=thesis": ["robot=thesis_pd", "sim=thesis"]}


def sink(overrides: list[str], seconds: float) -> dict[str, float]:
    """Sole-corner depth below the floor (mm, deepest and mean) and torso height (m) after standing `seconds`."""
    sim = make_env("walk", num_envs=1, overrides=overrides).sim
    model, data = sim.model, mujoco.MjData(sim.model)
    data.qpos[:], data.ctrl[:] = sim.ready_qpos, sim.ready_joints
    mujoco.mj_forward(model, data)
    for _ in range(int(round(seconds / model.opt.timestep))):
        mujoco.mj_step(model, data)
    z = data.site_xpos[sim.corner_sites, 2]
    return {"timeconst_ms": 1000 * float(model.geom_solref[0, 0]), "deepest_mm": -1000 * float(z.min()),
            "mean_mm": -1000 * float(z.mean()), "torso_z_m": float(data.qpos[sim.root_qpos + 2])}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--physics", nargs="+", default=["none", "soft_contacts"])
    parser.add_argument("--seconds", type=float, default=2.0)
    args = parser.parse_args()
    print("| profile | physics | contact time constant (ms) | deepest corner (mm) | mean corner (mm) | torso z (m) |")
    print("|---|---|---|---|---|---|")
    for name, base in PROFILES.items():
        for physics in args.physics:
            r = sink(base + ([] if physics == "none" else physics_overrides(physics)), args.seconds)
            print(f"| {name} | {physics} | {r['timeconst_ms']:.0f} | {r['deepest_mm']:.2f} | {r['mean_mm']:.2f} | {r['torso_z_m']:.4f} |")


if __name__ == "__main__":
    main()
