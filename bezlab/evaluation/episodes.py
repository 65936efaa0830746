"""Run each robot of a batched env for one episode and collect what the metrics need."""

from __future__ import annotations

import math

import torch
from torchrl.envs.utils import ExplorationType, set_exploration_type

from bezlab.envs.terms.rewards import velocity_forward
from bezlab.evaluation.gait import GaitCounter
from bezlab.robot import constants as C


def head_pitch(quat: torch.Tensor) -> torch.Tensor:
    """Lean of the head about the world y axis (rad) from (w, x, y, z) quaternions [N,4]."""
    w, x, y, z = quat.unbind(-1)
    return torch.asin((2 * (w * y - z * x)).clamp(-1, 1))


LEG_JOINTS = [C.joint_index(j) for j in C.ACTUATOR_GROUPS["legs"]]
SATURATED = C.ACTION_SATURATED  # |action| at or above this is at the bound (the reward term action_saturated's too)
BALL_MOVED = 0.01  # m: the ball has been kicked once it is this far from where it started


@torch.no_grad()
def run_episodes(env, policy=None, follow_through_s: float | None = None,
                 ignore_terminations: tuple[str, ...] = (), run_on_s: float | None = None) -> dict[str, torch.Tensor]:
    """One episode per robot, deterministic policy (None: zero actions). An attempt ends when
    the env says done, except for the terminations named in `ignore_terminations` (training
    devices such as "ball in goal", which would cut the attempt before the robot falls), or
    `follow_through_s` after the ball first moves (the whole kick, falls after contact included).
    `run_on_s`: the env's episode limit was raised by this much (the attempt's own limit is the
    rest); each robot is simulated on past its attempt until run_on_s after the ball first moved in it
    (or the raised limit) and `fell_run_on` / `unstable_run_on` say whether it fell / blew up
    anywhere in that longer run. Every other figure is the attempt's alone.

    Returns per-episode tensors: duration_s, progress_velocity (m/s of distance to the goal
    closed), toward_goal_velocity (mean of unit(goal - torso) . v_xy, the thesis's
    VelocityForwardReward), mean_abs_pitch_deg, fell (torso below the configured fall height
    anywhere in the attempt),
    reached_goal, unstable (the env reset the robot because its physics blew up), return, the torso's x distance, highest rise, top x/z speeds and number of
    flight phases (all sole corners off the floor), action smoothness (action_delta: mean |a_t -
    a_t-1| of the leg actions the joint targets were set from (after `task.action_filter_hz`'s
    low-pass, where set) per control step; saturated: share of them at the bound),
    the gait (double_support and flight: shares of the attempt's steps on both feet and on
    neither, touchdowns_per_s; bezlab.evaluation.gait), the torso path's end and, with a ball,
    the ball's start and end, its top speed, its closest approach to the goal (ball_goal_min_dist, m) and when it first moved (kick_time_s, NaN if never)."""
    n = env.num_envs
    fall_z = env.fall_height
    # the terminations that still end an attempt (a mask over env.term_terms), None: all of them
    kept = torch.tensor([t.name not in ignore_terminations for t in env.term_terms], dtype=torch.bool)
    kept = None if kept.all() else kept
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
    toward_sum, delta_sum, saturated_sum = torch.zeros(n), torch.zeros(n), torch.zeros(n)
    prev_action = torch.zeros(n, len(LEG_JOINTS))
    gait = GaitCounter(n)
    kick_step = torch.full((n,), -1)  # the step the ball first moved, -1 before
    follow_steps = None if follow_through_s is None else int(round(follow_through_s / env.sim.control_dt))
    on_steps = None if run_on_s is None else int(round(run_on_s / env.sim.control_dt))
    attempt_steps = env.max_steps - (on_steps or 0)  # the attempt's own episode limit
    running = active.clone()  # still simulated: in its attempt, or run on past it
    fell_on, unstable_on = fell.clone(), unstable.clone()
    with set_exploration_type(ExplorationType.DETERMINISTIC):
        for step in range(env.max_steps):
            td["action"] = torch.zeros(n, 18) if policy is None else policy(td)["action"]
            out = env.step(td)
            legs = env.applied_action[:, LEG_JOINTS]  # clamped, and low-passed where the task filters it
            nxt, s = out["next"], env.state
            live = active.clone()
            steps += live.float()
            pitch_sum += torch.where(live, head_pitch(s.head_quat).abs(), 0.0)
            ret += torch.where(live, nxt["reward"].squeeze(-1), 0.0)
            toward_sum += torch.where(live, velocity_forward(s), 0.0)  # the reward term's reading, uncapped
            delta_sum += torch.where(live, (legs - prev_action).abs().mean(-1), 0.0)
            saturated_sum += torch.where(live, (legs.abs() >= SATURATED).float().mean(-1), 0.0)
            prev_action = legs
            fell |= live & (s.torso_pos[:, 2] < fall_z)
            unstable |= live & nxt["unstable"].squeeze(-1)
            fell_on |= running & (s.torso_pos[:, 2] < fall_z)
            unstable_on |= running & nxt["unstable"].squeeze(-1)
            end_dist = torch.where(live, s.goal_distance, end_dist)
            end_pos = torch.where(live[:, None], s.torso_pos, end_pos)
            rise_max = torch.where(live, torch.maximum(rise_max, s.torso_pos[:, 2] - start_pos[:, 2]), rise_max)
            vz_max = torch.where(live, torch.maximum(vz_max, s.lin_vel_world[:, 2]), vz_max)
            vx_max = torch.where(live, torch.maximum(vx_max, s.lin_vel_world[:, 0]), vx_max)
            gait.update(s.foot_contact, live)
            if ball_end is not None:
                ball_end = torch.where(live[:, None], s.ball_pos, ball_end)
                ball_speed_max = torch.maximum(ball_speed_max,
                                               torch.where(live, s.ball_vel[:, :2].norm(dim=-1), 0.0))
                ball_goal_min = torch.where(live, torch.minimum(
                    ball_goal_min, (s.ball_pos[:, :2] - env.goal_xy).norm(dim=-1)), ball_goal_min)
                moved = (s.ball_pos[:, :2] - ball_start[:, :2]).norm(dim=-1) > BALL_MOVED
                kick_step = torch.where(live & moved & (kick_step < 0), step, kick_step)
            done = nxt["done"].squeeze(-1)
            if kept is not None:  # done only by what is not ignored: unstable, the other terms (the
                # loop's range is the time limit; a time-out term may be an ignored one)
                fired = torch.stack([nxt["termination_terms", t.name].squeeze(-1) for t in env.term_terms], -1)
                done = nxt["unstable"].squeeze(-1) | (fired & kept).any(-1)
            kicked_for = torch.where(kick_step >= 0, step - kick_step, -1)  # steps since the kick
            ended = done | (step + 1 >= attempt_steps)
            if follow_steps is not None:
                ended |= kicked_for >= follow_steps
            active &= ~ended
            running = active.clone() if on_steps is None else running & ~(done | (kicked_for >= on_steps))
            if not running.any():
                break
            td = env.step_mdp(out)
    duration = steps * env.sim.control_dt
    per_step = steps.clamp_min(1)
    result = {
        "duration_s": duration,
        "progress_velocity": (start_dist - end_dist) / duration.clamp_min(1e-6),
        "toward_goal_velocity": toward_sum / per_step,
        "action_delta": delta_sum / per_step, "saturated": saturated_sum / per_step,
        "mean_abs_pitch_deg": pitch_sum / per_step * 180 / math.pi,
        "fell": fell, "unstable": unstable, "reached_goal": end_dist < 0.1 + 1e-6, "return": ret, "end_pos": end_pos,
        "distance_x": end_pos[:, 0] - start_pos[:, 0], "rise_z_max": rise_max,
        "velocity_z_max": vz_max, "velocity_x_max": vx_max,
        **gait.result(steps, duration),
    }
    if on_steps is not None:
        result |= {"fell_run_on": fell_on, "unstable_run_on": unstable_on}
    if ball_end is not None:
        result |= {"ball_start": ball_start, "ball_end": ball_end, "ball_speed_max": ball_speed_max,
                   "ball_goal_min_dist": ball_goal_min,
                   "kick_time_s": torch.where(kick_step >= 0, kick_step.float() * env.sim.control_dt, math.nan)}
    return result
