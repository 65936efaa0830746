"""The skills table of the README, regenerated from the shipped policies:

    .venv/bin/python experiments/results/skills_table.py --episodes 10 --seed 7 > experiments/results/skills.md

Each shipped policy (bezlab/policies/*.pt) is evaluated with `bezlab-eval`'s own code in its
training physics and in held-out profiles (conf/physics/), on an evaluation seed that is not a
training seed; the table says the profile, the attempts and the seed.
"""

from __future__ import annotations

import argparse
import sys

from bezlab import policies
from bezlab.cli import run_eval
from bezlab.evaluation.metrics import STAND_S
from bezlab.evaluation.transfer import physics_overrides

COLUMNS = {  # task -> (metric keys to show, in order)
    "walk": ["velocity_straight_m_s", "velocity_random_m_s", "pitch_deg", "fell_of_{n}", "fell_random_of_{n}",
             "velocity_long_m_s", "fell_long_of_{n}", "action_delta", "saturated_pct", "unstable_of_{n}"],
    "kick": ["kick_velocity_m_s", "accuracy_of_{n}", "pitch_deg", "fell_of_{n}", f"fell_in_{STAND_S:g}s_of_{{n}}", "action_delta",
             "saturated_pct", "unstable_of_{n}"],
    "jump": ["jumps_in_a_row", "distance_z_m", "velocity_z_m_s", "distance_x_m", "velocity_x_m_s", "pitch_deg",
             "fell_of_{n}", "action_delta", "saturated_pct", "unstable_of_{n}"],
}


def show(value) -> str:
    return "n/a" if value is None else f"{value:.3f}" if isinstance(value, float) else str(value)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--episodes", type=int, default=10)
    parser.add_argument("--seed", type=int, default=7, help="evaluation seed (training used 0)")
    parser.add_argument("--physics", nargs="*", default=["strict_servo", "low_friction", "soft_contacts"])
    parser.add_argument("--policies", nargs="*", default=None, help="default: every shipped policy")
    args = parser.parse_args(argv)
    print(f"# Skills: shipped policies, {args.episodes} attempts each, evaluation seed {args.seed}\n")
    print(f"`{' '.join(['python', *sys.argv])}`\n")
    for name in args.policies or policies.available():
        path = str(policies.path(name))
        rows = []
        for profile in [None, *args.physics]:
            extra = [] if profile is None else physics_overrides(profile)
            if rows and "robot=bez " not in rows[0][1] + " " and any(o.startswith("robot.") for o in extra):
                rows.append((profile, "n/a: a profile of the default servos", ["" for _ in keys]))
                continue
            task, r = run_eval(path, args.episodes, extra, seed=args.seed)
            keys = [k.format(n=args.episodes) for k in COLUMNS[task]]
            rows.append((profile or "training physics", r["profile"], [show(r.get(k)) for k in keys]))
        print(f"## {name} ({task})\n")
        print("| physics | profile | " + " | ".join(keys) + " |")
        print("|---|---|" + "---|" * len(keys))
        for physics, prof, cells in rows:
            print(f"| {physics} | {prof} | " + " | ".join(cells) + " |")
        print()


if __name__ == "__main__":
    main()
