"""Run each robot of a batched env for one episode and collect what the metrics need."""

from __future__ import annotations

import math

import torch
from torchrl.envs.utils import ExplorationType, set_exploration_type

from bezlab.robot import constants as C


def head_pitch(quat: torch.Tensor) -> torch.Tensor:
    """Lean of the head about the world y axis (rad) from (w, x, y, z) quaternions [N,4]."""
    w, x, y, z = quat.unbind(-1)
    return torch.asin((2 * (w * y - z * x)).clamp(-1, 1))


@torch.no_grad()
def run_episodes(env, policy=None) -> dict[str, torch.Tensor]:
    """One episode per robot, deterministic policy (None: zero actions). Returns per-episode
    tensors: duration_s, progress_velocity (m/s toward the goal), mean_abs_pitch_deg, fell,
    reached_goal, unstable (the env reset the robot because its physics blew up), return, the torso's x distance, highest rise, top x/z speeds and number of
    flight phases (all sole corners off the floor), plus the torso path's end and, with a ball, the ball's start
    and end, its top speed and its closest approach to the goal (ball_goal_min_dist, m)."""
    n = env.num_envs
    td = env.reset()
    s = env.state
    start_dist = (env.goal_xy - s.torso_pos[:, :2]).norm(dim=-1)
    active = torch.ones(n, dtype=torch.bool)
    steps = torch.zeros(n)
    pitch_sum, ret = torch.zeros(n), torch.zeros(n)
    fell = torch.zeros(n, dtype=torch.bool)
    unstable = torch.zeros(n, dtype=torch.bool)  # the attempt's physics blew up: it is not a result
    end_dist = start_dist.clone()
    end_pos = s.torso_pos.clone()
    ball_start = s.ball_pos.clone() if s.ball_pos is not None else None
    ball_end = ball_start.clone() if ball_start is not None else None
    ball_speed_max = torch.zeros(n)
    ball_goal_min = (ball_start[:, :2] - env.goal_xy).norm(dim=-1) if ball_start is not None else None
    # jumps: the torso's rise, speeds, and flight phases (every sole corner off the floor)
    start_pos = s.torso_pos.clone()
    rise_max, vz_max, vx_max = torch.zeros(n), torch.zeros(n), torch.zeros(n)
    flights, airborne = torch.zeros(n), torch.zeros(n, dtype=torch.bool)
    with set_exploration_type(ExplorationType.DETERMINISTIC):
        for _ in range(env.max_steps):
            td["action"] = torch.zeros(n, 18) if policy is None else policy(td)["action"]
            out = env.step(td)
            nxt, s = out["next"], env.state
            live = active.clone()
            steps += live.float()
            pitch_sum += torch.where(live, head_pitch(s.head_quat).abs(), 0.0)
            ret += torch.where(live, nxt["reward"].squeeze(-1), 0.0)
            fell |= live & (s.torso_pos[:, 2] < C.FALL_HEIGHT)
            unstable |= live & nxt["unstable"].squeeze(-1)
            end_dist = torch.where(live, s.goal_distance, end_dist)
            end_pos = torch.where(live[:, None], s.torso_pos, end_pos)
            rise_max = torch.where(live, torch.maximum(rise_max, s.torso_pos[:, 2] - start_pos[:, 2]), rise_max)
            vz_max = torch.where(live, torch.maximum(vz_max, s.lin_vel_world[:, 2]), vz_max)
            vx_max = torch.where(live, torch.maximum(vx_max, s.lin_vel_world[:, 0]), vx_max)
            in_air = (s.foot_contact < 0).all(-1)
            flights += (live & in_air & ~airborne).float()  # a new flight phase begins
            airborne = in_air
            if ball_end is not None:
                ball_end = torch.where(live[:, None], s.ball_pos, ball_end)
                ball_speed_max = torch.maximum(ball_speed_max,
                                               torch.where(live, s.ball_vel[:, :2].norm(dim=-1), 0.0))
                ball_goal_min = torch.where(live, torch.minimum(
                    ball_goal_min, (s.ball_pos[:, :2] - env.goal_xy).norm(dim=-1)), ball_goal_min)
            active &= ~nxt["done"].squeeze(-1)
            if not active.any():
                break
            td = env.step_mdp(out)
    duration = steps * env.sim.control_dt
    result = {
        "duration_s": duration,
        "progress_velocity": (start_dist - end_dist) / duration.clamp_min(1e-6),
        "mean_abs_pitch_deg": pitch_sum / steps.clamp_min(1) * 180 / math.pi,
        "fell": fell, "unstable": unstable, "reached_goal": end_dist < 0.1 + 1e-6, "return": ret, "end_pos": end_pos,
        "distance_x": end_pos[:, 0] - start_pos[:, 0], "rise_z_max": rise_max,
        "velocity_z_max": vz_max, "velocity_x_max": vx_max, "flights": flights,
    }
    if ball_end is not None:
        result |= {"ball_start": ball_start, "ball_end": ball_end, "ball_speed_max": ball_speed_max,
                   "ball_goal_min_dist": ball_goal_min}
    return result
