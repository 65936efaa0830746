"""The thesis's evaluation tables, one function per task, over `episodes` attempts each."""

from __future__ import annotations

import json
import math
from collections.abc import Callable

from bezlab.envs.terms.kick import direction_error
from bezlab.evaluation.episodes import run_episodes


def mean_of(values, scored) -> float | None:
    """The mean over the scored attempts; None when no attempt can be scored."""
    return float(values[scored].float().mean()) if scored.any() else None


def percent_of(values, scored) -> float | None:
    """mean_of as a percentage (values are shares in [0, 1])."""
    mean = mean_of(values, scored)
    return None if mean is None else 100 * mean


def count_of(flags, scored) -> int:
    return int((flags & scored).sum())


def smoothness(r: dict, scored) -> dict:
    """The leg actions' mean |change| per control step and the share of them at the bound (%)."""
    return {"action_delta": mean_of(r["action_delta"], scored),
            "saturated_pct": percent_of(r["saturated"], scored)}


def gait(r: dict, scored) -> dict:
    """The shares of the attempt's steps on both feet and in flight (%), and touchdowns per second."""
    return {"double_support_pct": percent_of(r["double_support"], scored),
            "flight_pct": percent_of(r["flight"], scored),
            "touchdowns_per_s": mean_of(r["touchdowns_per_s"], scored)}


FOLLOW_THROUGH_S = 2.0  # a kick attempt lasts this long after the ball first moves
# ...and is run on until this long after it, the episode limit raised to hold that: a robot that
# stands through the 2 s and falls next has not finished its kick (policy:kick_steady, shipped as
# the kick until 2026-12-21, fell in 17 of 40 attempts of its own 3 s episode, 40 of 40 within 5 s,
# 14 of 100 within the 2 s)
STAND_S = 5.0
# terminations that shape kick training but would end an attempt before its outcome is known
KICK_TRAINING_ONLY = ("ball_in_goal", "ball_out_of_bound", "too_far")


# The walk-on attempt's goal, straight ahead beyond reach in any episode: the thesis's goal 2 m
# ahead ends an attempt after about 2 s, and policy:walk_thesis_pd of 2026-12-22 (1.03 m/s, no
# fall in 10 there) fell forward in 10 of 10 within 6.2 m when its goal was farther
LONG_GOAL_M = 100.0


def walk_metrics(make_env: Callable, policy) -> dict[str, float]:
    """Walk: average velocity toward a straight goal (goal_straight_m ahead) and toward random goals (the mean of
    unit(goal - torso) . v_xy over the attempt, as the thesis's reward; progress_*: distance to
    the goal closed per second), pitch, fell. *_long: the robot walks on toward a goal
    LONG_GOAL_M ahead for the whole episode (episode_long_s: its mean length, shorter where it fell).
    Here and in every task, an attempt whose physics went unstable is counted (unstable_of_n)
    and left out of every other figure."""
    straight_env = make_env(["task.params.goal_mode=fixed"])
    goal_m = getattr(straight_env, "base_env", straight_env).task.distance
    straight = run_episodes(straight_env, policy)
    random = run_episodes(make_env(["task.params.goal_mode=random"]), policy)
    long = run_episodes(make_env(["task.params.goal_mode=fixed", f"task.params.distance={LONG_GOAL_M}"]), policy)
    n = len(straight["fell"])
    ok, ok_random, ok_long = ~straight["unstable"], ~random["unstable"], ~long["unstable"]
    return {
        "goal_straight_m": goal_m,  # the straight attempt's goal (the policy's task.params.distance; the thesis's: 2 m)
        "velocity_straight_m_s": mean_of(straight["toward_goal_velocity"], ok),
        "velocity_random_m_s": mean_of(random["toward_goal_velocity"], ok_random),
        "progress_straight_m_s": mean_of(straight["progress_velocity"], ok),
        "progress_random_m_s": mean_of(random["progress_velocity"], ok_random),
        "pitch_deg": mean_of(straight["mean_abs_pitch_deg"], ok),
        f"fell_of_{n}": count_of(straight["fell"], ok),
        f"fell_random_of_{n}": count_of(random["fell"], ok_random),
        f"reached_goal_of_{n}": count_of(straight["reached_goal"], ok),
        "episode_s": mean_of(straight["duration_s"], ok),
        "velocity_long_m_s": mean_of(long["toward_goal_velocity"], ok_long),
        f"fell_long_of_{n}": count_of(long["fell"], ok_long),
        "episode_long_s": mean_of(long["duration_s"], ok_long),
        **smoothness(straight, ok),
        **gait(straight, ok),
        f"unstable_of_{n}": int((~ok).sum()),
        f"unstable_random_of_{n}": int((~ok_random).sum()),
        f"unstable_long_of_{n}": int((~ok_long).sum()),
    }


def kick_metrics(make_env: Callable, policy) -> dict[str, float]:
    """Kick: kick velocity (the ball's top speed, m/s, mean over attempts); accuracy, the
    attempts whose ball came within task.params.goal_radius (0.1 m) of the goal (1, 0) while the
    attempt lasted; pitch; fell. An attempt lasts until FOLLOW_THROUGH_S after the ball first
    moves (or the episode's end): reaching the goal area or leaving the training bounds does not
    end it, so a fall after contact is a fall. fell_in_5s: the same attempts run on until STAND_S
    after the ball first moved (the episode limit raised by STAND_S), a fall anywhere in them.
    Also the ball's travel and, over the attempts whose ball moved more than 5 cm, the angle
    between its path (start to end) and the goal direction."""
    env = make_env([])
    # one run: each attempt within its own episode limit, then on to STAND_S past the kick (the
    # limit only truncates episodes, so raising it changes nothing else the env computes)
    env.max_steps += int(round(STAND_S / env.sim.control_dt))
    r = run_episodes(env, policy, follow_through_s=FOLLOW_THROUGH_S, ignore_terminations=KICK_TRAINING_ONLY,
                     run_on_s=STAND_S)
    n = len(r["fell"])
    start, end = r["ball_start"][:, :2], r["ball_end"][:, :2]
    radius = float(env.task.cfg.get("goal_radius", 0.1))
    ok = ~r["unstable"]
    moved = ok & ((end - start).norm(dim=-1) > 0.05)
    angle = mean_of(direction_error(start, end, env.goal_xy), moved)
    return {
        "kick_velocity_m_s": mean_of(r["ball_speed_max"], ok),
        f"accuracy_of_{n}": count_of(r["ball_goal_min_dist"] <= radius, ok),
        "pitch_deg": mean_of(r["mean_abs_pitch_deg"], ok),
        f"fell_of_{n}": count_of(r["fell"], ok),
        f"fell_in_{STAND_S:g}s_of_{n}": count_of(r["fell_run_on"], ok & ~r["unstable_run_on"]),
        "ball_travel_m": mean_of((end - start).norm(dim=-1), ok),
        "ball_angle_error_deg": None if angle is None else angle * 180 / math.pi,
        "episode_s": mean_of(r["duration_s"], ok),
        "kick_time_s": mean_of(r["kick_time_s"], ok & r["kick_time_s"].isfinite()),
        **smoothness(r, ok),
        **gait(r, ok),
        f"unstable_of_{n}": int((~ok).sum()),
    }


def jump_metrics(make_env: Callable, policy) -> dict[str, float]:
    """Jump: distance x and z (highest torso rise), top velocity x and z, jumps in a row (flight
    phases per attempt), pitch, fell."""
    ep = run_episodes(make_env([]), policy)
    n = len(ep["fell"])
    ok = ~ep["unstable"]
    return {
        "distance_x_m": mean_of(ep["distance_x"], ok),
        "distance_z_m": mean_of(ep["rise_z_max"], ok),
        "velocity_x_m_s": mean_of(ep["velocity_x_max"], ok),
        "velocity_z_m_s": mean_of(ep["velocity_z_max"], ok),
        "jumps_in_a_row": mean_of(ep["flights"], ok),
        "pitch_deg": mean_of(ep["mean_abs_pitch_deg"], ok),
        f"fell_of_{n}": count_of(ep["fell"], ok),
        "episode_s": mean_of(ep["duration_s"], ok),
        **smoothness(ep, ok),
        f"unstable_of_{n}": int((~ok).sum()),
    }


TASK_METRICS: dict[str, Callable] = {"walk": walk_metrics, "jump": jump_metrics, "kick": kick_metrics}

# The thesis's figures (trained / previous method) for the table's last columns.
THESIS = {
    "walk": {"goal_straight_m": (2.0, 2.0), "velocity_straight_m_s": (1.0, 0.1), "velocity_random_m_s": (0.55, 0.1),
             "pitch_deg": (6.0, 3.0), "fell_of_10": (2, 0)},
    "kick": {"kick_velocity_m_s": (1.3, 0.3), "accuracy_of_10": (9, 4), "pitch_deg": (7.0, 3.0),
             "fell_of_10": (2, 0)},
    "jump": {"distance_x_m": (0.8, ""), "distance_z_m": (0.35, ""), "velocity_x_m_s": (1.82, ""),
             "velocity_z_m_s": (1.51, ""), "jumps_in_a_row": (6, ""), "pitch_deg": (6.5, ""),
             "fell_of_10": (1, "")},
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
        shown = f"{value:.3f}" if isinstance(value, float) else "n/a" if value is None else str(value)
        lines.append(f"| {key} | {shown} | {ref[0]} | {ref[1]} |")
    return "\n".join(lines)


def write_reports(task: str, results: dict, out_prefix, label: str = "bezlab") -> None:
    """eval.json and eval.md beside each other."""
    with open(f"{out_prefix}.json", "w") as f:
        json.dump({"task": task, **results}, f, indent=2)
    with open(f"{out_prefix}.md", "w") as f:
        f.write(markdown_table(task, results, label) + "\n")
