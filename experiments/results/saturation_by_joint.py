"""Which leg joints of a shipped policy sit at the action bound, and at which end:

    .venv/bin/python experiments/results/saturation_by_joint.py --policies walk_thesis_pd walk

bezlab-eval's `saturated_pct` is the share of leg actions at |a| >= 0.99 (a joint target
`task.action_scale` from the ready pose). This splits it by joint and by bound, over `--robots`
robots walking to the straight goal (deterministic, up to `--seconds`): a joint that rests at one
bound holds a posture at the range's end; one that flips between the bounds is bang-bang.
"""

from __future__ import annotations

import argparse

from servo_load import attempt_args, attempt_steps, load_straight

from bezlab.evaluation.episodes import LEG_JOINTS, SATURATED
from bezlab.robot import constants as C

LEG_NAMES = C.ACTUATOR_GROUPS["legs"]  # in LEG_JOINTS order


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    attempt_args(parser, ["walk_thesis_pd", "walk"], robots=10, seconds=2.0)
    args = parser.parse_args(argv)
    print(f"{args.robots} robots, straight goal, seed {args.seed}, up to {args.seconds} s each\n")
    for name in args.policies:
        env, actor, cfg = load_straight(name, args.robots, args.seed)
        a = attempt_steps(env, actor, args.seconds, lambda e, td: td["action"][:, LEG_JOINTS].clamp(-1, 1))
        upper, lower = (a >= SATURATED).float().mean(0), (a <= -SATURATED).float().mean(0)
        print(f"## {name}: {100 * (upper + lower).mean():.1f} % of leg actions at the bound "
              f"(action_scale {cfg.task.action_scale} rad)\n")
        print("| joint | at +bound | at -bound | mean action |\n|---|---|---|---|")
        for j, joint in enumerate(LEG_NAMES):
            if upper[j] + lower[j] > 0.005:
                print(f"| {joint} | {100 * upper[j]:.1f} % | {100 * lower[j]:.1f} % | {a[:, j].mean():+.2f} |")
        print()


if __name__ == "__main__":
    main()
