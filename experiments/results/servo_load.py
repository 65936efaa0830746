"""How hard the shipped skills drive their leg servos, and what a held-out profile leaves them:

    .venv/bin/python experiments/results/servo_load.py --policies walk kick --physics none strict_servo

For each shipped policy (deterministic, `--robots` robots from rest, `--seconds` of its attempt
or until it ends), the leg joint-steps whose drive torque (the servo's clipped duty, without the
back-EMF, which MuJoCo applies as joint damping) is at the clip (>= 99 % of the profile's stall
torque) and above 80 % of the nominal stall torque, the most a tired servo
(physics=strict_servo) gives. A gait that spends half its leg steps above that cannot be played
back on tired servos: it must change, and docs/physics.md puts the figures beside the held-out
speeds.
"""

from __future__ import annotations

import argparse

import torch
from torchrl.envs.utils import ExplorationType, set_exploration_type

from bezlab import policies
from bezlab.evaluation.episodes import LEG_JOINTS as LEGS
from bezlab.evaluation.policy import load_policy
from bezlab.evaluation.transfer import physics_overrides
from bezlab.robot import constants as C

TIRED = 0.8  # physics=strict_servo's torque_scale


@torch.no_grad()
def attempt_steps(env, actor, seconds: float, read) -> torch.Tensor:
    """`read(env, td)` [N, ...] at every control step, of the robots still in their attempt,
    concatenated over the steps [K, ...] (deterministic policy, up to `seconds`)."""
    td = env.reset()
    alive = torch.ones(env.num_envs, dtype=torch.bool)
    rows = []
    with set_exploration_type(ExplorationType.DETERMINISTIC):
        for _ in range(int(round(seconds / env.sim.control_dt))):
            td = actor(td)
            out = env.step(td)
            rows.append(read(env, td)[alive])
            alive &= ~out["next", "done"].squeeze(-1)
            if not alive.any():
                break
            td = env.step_mdp(out)
    return torch.cat(rows)


def attempt_args(parser: argparse.ArgumentParser, policies: list[str], robots: int, seconds: float) -> None:
    """The options the results scripts share: --policies (shipped names or checkpoint paths),
    --robots, --seconds and --seed."""
    parser.add_argument("--policies", nargs="*", default=policies, help="shipped names or checkpoint paths")
    parser.add_argument("--robots", type=int, default=robots)
    parser.add_argument("--seconds", type=float, default=seconds)
    parser.add_argument("--seed", type=int, default=7, help="evaluation seed (training used 0)")


def policy_path(name: str) -> str:
    """The checkpoint of a shipped policy's name, or `name` itself if it is a checkpoint path."""
    return name if name.endswith(".pt") else str(policies.path(name))


def load_straight(name: str, robots: int, seed: int, overrides: list[str] = ()):
    """(env, actor, cfg) of a shipped policy by name or of a checkpoint path; a walk toward the
    straight goal."""
    over = [*overrides, *(["task.params.goal_mode=fixed"] if "kick" not in name else [])]
    return load_policy(policy_path(name), robots, over, seed=seed)


def leg_drive_torques(env, actor, seconds: float) -> torch.Tensor:
    """|drive torque| of every leg joint at every control step a robot is still in its attempt [K]."""
    return attempt_steps(env, actor, seconds, lambda e, td: e.state.joint_torque[:, LEGS].abs()).flatten()


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    attempt_args(parser, ["walk", "kick"], robots=20, seconds=2.0)
    parser.add_argument("--physics", nargs="*", default=["none", "strict_servo"], help="none: training physics")
    args = parser.parse_args(argv)
    print(f"{args.robots} robots, seed {args.seed}, up to {args.seconds} s each\n")
    print("| policy | goals | physics | leg steps at the clip | above 80 % of nominal stall | mean torque / stall |")
    print("|---|---|---|---|---|---|")
    for name in args.policies:
        goals = [None] if "kick" in name else ["fixed", "random"]
        for goal in goals:
            for profile in args.physics:
                over = [] if profile == "none" else physics_overrides(profile)
                over += [] if goal is None else [f"task.params.goal_mode={goal}"]
                env, actor, cfg = load_policy(policy_path(name), args.robots, over, seed=args.seed)
                servo = cfg.robot.servo.legs
                stall = C.SERVOS[servo.model]["stall_torque"]
                clip = stall * float(servo.get("torque_scale", 1.0))
                tau = leg_drive_torques(env, actor, args.seconds)
                print(f"| {name} | {goal or '-'} | {profile if profile != 'none' else 'training'} "
                      f"| {100 * (tau >= 0.99 * clip).float().mean():.1f} % "
                      f"| {100 * (tau > TIRED * stall).float().mean():.1f} % | {(tau / stall).mean():.2f} |")


if __name__ == "__main__":
    main()
