"""The thesis's evaluation tables, one function per task, over `episodes` attempts each."""

from __future__ import annotations

import json
from collections.abc import Callable

from bezlab.evaluation.episodes import run_episodes


def walk_metrics(make_env: Callable, policy) -> dict[str, float]:
    """Walk: average velocity toward a straight goal and toward random goals, pitch, fell."""
    straight = run_episodes(make_env(["task.params.goal_mode=fixed"]), policy)
    random = run_episodes(make_env(["task.params.goal_mode=random"]), policy)
    n = len(straight["fell"])
    return {
        "velocity_straight_m_s": float(straight["progress_velocity"].mean()),
        "velocity_random_m_s": float(random["progress_velocity"].mean()),
        "pitch_deg": float(straight["mean_abs_pitch_deg"].mean()),
        f"fell_of_{n}": int(straight["fell"].sum()),
        f"fell_random_of_{n}": int(random["fell"].sum()),
        f"reached_goal_of_{n}": int(straight["reached_goal"].sum()),
        "episode_s": float(straight["duration_s"].mean()),
    }


TASK_METRICS: dict[str, Callable] = {"walk": walk_metrics}

# The thesis's figures (trained / previous method) for the table's last columns.
THESIS = {
    "walk": {"velocity_straight_m_s": (1.0, 0.1), "velocity_random_m_s": (0.55, 0.1),
             "pitch_deg": (6.0, 3.0), "fell_of_10": (2, 0)},
}


def evaluate(task: str, make_env: Callable, policy) -> dict[str, float]:
    if task not in TASK_METRICS:
        raise ValueError(f"no metrics for task {task!r}; tasks with metrics: {sorted(TASK_METRICS)}")
    return TASK_METRICS[task](make_env, policy)


def markdown_table(task: str, results: dict[str, float], label: str = "bezlab") -> str:
    thesis = THESIS.get(task, {})
    lines = [f"| metric | {label} | thesis (trained) | thesis (previous method) |", "|---|---|---|---|"]
    for key, value in results.items():
        ref = thesis.get(key, ("", ""))
        shown = f"{value:.3f}" if isinstance(value, float) else str(value)
        lines.append(f"| {key} | {shown} | {ref[0]} | {ref[1]} |")
    return "\n".join(lines)


def write_reports(task: str, results: dict, out_prefix) -> None:
    """eval.json and eval.md beside each other."""
    with open(f"{out_prefix}.json", "w") as f:
        json.dump({"task": task, **results}, f, indent=2)
    with open(f"{out_prefix}.md", "w") as f:
        f.write(markdown_table(task, results) + "\n")
