"""How a walk gets going: its speed toward the goal from standstill, per quarter second.

    .venv/bin/python experiments/results/start_profile.py --policies walk_thesis_pd walk_thesis_pd_ground
    .venv/bin/python experiments/results/start_profile.py --policies outputs/<run>/checkpoint.pt

The thesis's straight attempt is 2 m from a standstill, so a walk's average over it is set by how
fast it starts as much as by how fast it cruises. Over `--robots` robots walking toward a goal 100 m
ahead (deterministic, up to `--seconds`), the mean of unit(goal - torso) . v_xy over the robots
still up, in windows of `--window` s, and when they have covered 2 m (mean over those that did).
"""

from __future__ import annotations

import argparse

import torch
from servo_load import attempt_args, load_straight
from torchrl.envs.utils import ExplorationType, set_exploration_type

from bezlab.envs.terms.rewards import velocity_forward

THESIS_GOAL_M = 2.0


@torch.no_grad()
def start_profile(env, actor, seconds: float, window: float) -> tuple[list[float], float | None, int]:
    """(mean speed toward the goal per window, mean time to cover THESIS_GOAL_M in s or None,
    robots that covered it)."""
    dt = env.sim.control_dt
    td = env.reset()
    start = env.state.torso_pos[:, :2].clone()
    up = torch.ones(env.num_envs, dtype=torch.bool)
    reached = torch.full((env.num_envs,), float("nan"))
    speeds, alive = [], []
    with set_exploration_type(ExplorationType.DETERMINISTIC):
        for step in range(int(round(seconds / dt))):
            out = env.step(actor(td))
            s = env.state
            speeds.append(velocity_forward(s))  # the reward term, uncapped
            alive.append(up.clone())
            covered = (s.torso_pos[:, :2] - start).norm(dim=-1) >= THESIS_GOAL_M
            reached = torch.where(covered & up & reached.isnan(), torch.tensor((step + 1) * dt), reached)
            up &= ~out["next", "done"].squeeze(-1)
            if not up.any():
                break
            td = env.step_mdp(out)
    v, a = torch.stack(speeds), torch.stack(alive).float()
    k = max(1, int(round(window / dt)))
    means = [float((v[i:i + k] * a[i:i + k]).sum() / a[i:i + k].sum().clamp_min(1)) for i in range(0, len(v) - k + 1, k)]
    got = ~reached.isnan()
    return means, (float(reached[got].mean()) if got.any() else None), int(got.sum())


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    attempt_args(parser, ["walk_thesis_pd", "walk_thesis_pd_ground"], robots=10, seconds=3.0)
    parser.add_argument("--window", type=float, default=0.25, help="seconds per mean")
    args = parser.parse_args(argv)
    print(f"{args.robots} robots toward a goal 100 m ahead, seed {args.seed}; m/s per {args.window} s\n")
    for name in args.policies:
        env, actor, _ = load_straight(name, args.robots, args.seed, ["task.params.distance=100.0"])
        means, t2, n2 = start_profile(env, actor, args.seconds, args.window)
        shown = "n/a" if t2 is None else f"{t2:.2f} s ({THESIS_GOAL_M / t2:.3f} m/s), {n2} of {args.robots}"
        print(f"{name}: {' '.join(f'{m:.2f}' for m in means)} | {THESIS_GOAL_M:g} m in {shown}")


if __name__ == "__main__":
    torch.set_num_threads(1)
    main()
