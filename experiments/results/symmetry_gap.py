"""How lopsided a policy's gait is: the mirror-symmetry loss's gap, per leg joint pair.

    .venv/bin/python experiments/results/symmetry_gap.py --policies walk walk_thesis_pd
    .venv/bin/python experiments/results/symmetry_gap.py --policies outputs/<run>/checkpoint.pt

Over `--robots` robots walking to the straight goal (deterministic, up to `--seconds`), the
policy's mean action in each state's left-right mirror image against the mirror image of its
mean action (bezlab.objectives.symmetry.SymmetryLoss, coef 1): the mean square over the moving
joints, then by joint with left and right pooled (actions in [-1, 1], so 0 is a gait both legs
share and 4 the largest gap).
"""

from __future__ import annotations

import argparse

import torch
from servo_load import attempt_args, attempt_steps, load_straight

from bezlab.objectives.symmetry import SymmetryLoss
from bezlab.robot import constants as C


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    attempt_args(parser, ["walk", "walk_thesis_pd"], robots=32, seconds=2.5)
    args = parser.parse_args(argv)
    print(f"{args.robots} robots, straight goal, seed {args.seed}, up to {args.seconds} s each\n")
    for name in args.policies:
        env, actor, _ = load_straight(name, args.robots, args.seed)
        maps = env.mirror_maps()
        loss = SymmetryLoss(actor.module[0], maps["observation"], maps["action"], 1.0, env.free_joints)
        obs = attempt_steps(env, actor, args.seconds, lambda e, td: td["observation"])
        with torch.no_grad():
            squared = loss.gap(obs).pow(2)  # [steps, 18]
        total = float(squared[:, env.free_joints].mean())  # the loss at coef 1
        per_joint = squared.mean(0)
        print(f"## {name}: symmetry gap {total:.3f} over {len(obs)} robot-steps\n")
        print("| joint (left and right) | gap |\n|---|---|")
        for j, joint in enumerate(C.JOINT_NAMES):
            if joint.startswith("left_") and env.free_joints[j]:
                right = C.joint_index(joint.replace("left_", "right_"))
                print(f"| {joint[5:]} | {float(per_joint[[j, right]].mean()):.3f} |")
        print()


if __name__ == "__main__":
    main()
