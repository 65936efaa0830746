"""What several test files build: hand-made states for term tests, zero-action steps,
bezlab-train as a child process, and configs flattened to dotted keys."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import torch

from bezlab.envs.state import BezState
from bezlab.robot import constants as C


def standing_state(n: int = 2, ball: bool = False, **fields) -> BezState:
    """Bez standing still at the origin in the ready pose, goal at (1, 0); with `ball`, the ball
    0.175 m ahead at rest. `fields` replace any BezState field."""
    z = lambda *s: torch.zeros(n, *s)  # noqa: E731
    rep = lambda *v: torch.tensor([list(v)]).repeat(n, 1)  # noqa: E731
    base = dict(torso_pos=rep(0.0, 0.0, 0.32), torso_quat=rep(1.0, 0, 0, 0), lin_vel_world=z(3), lin_vel=z(3),
                ang_vel=z(3), accel=z(3), gravity=rep(0, 0, -1.0),
                joint_pos=torch.tensor(C.ready_pose_vector()).repeat(n, 1), joint_vel=z(18), joint_target=z(18),
                joint_torque=z(18), foot_contact=torch.ones(n, 8), head_quat=z(4), goal_xy=rep(1.0, 0.0),
                start_xy=z(2), action=z(18), prev_action=z(18), episode_step=torch.zeros(n, dtype=torch.long),
                dt=1 / 120)
    if ball:
        base |= dict(ball_pos=rep(0.175, 0.0, 0.08), ball_vel=z(3), ball_start_xy=rep(0.175, 0.0))
    base.update(fields)
    s = BezState(**base)
    s.extras["ready_pose"] = torch.tensor(C.ready_pose_vector())
    return s


def zero_step(env, td, n=1):
    """Step `n` times with zero action; return the last step's output and the next input."""
    for _ in range(n):
        td["action"] = torch.zeros(env.num_envs, 18)
        out = env.step(td)
        td = env.step_mdp(out)
    return out, td


def bezlab_train_cmd(args: list[str], cwd: Path, **kwargs) -> tuple[list[str], dict]:
    """The command and subprocess keywords of `bezlab-train args...` as a child process."""
    env = {**os.environ, "HYDRA_FULL_ERROR": "1", "RL_WARNINGS": "False"}
    return [sys.executable, "-m", "bezlab.train", *args], dict(cwd=cwd, env=env, **kwargs)


def bezlab_train(args: list[str], cwd: Path, timeout: float = 120) -> subprocess.CompletedProcess:
    """Run `bezlab-train args...` to the end; its output is captured (text)."""
    cmd, kw = bezlab_train_cmd(args, cwd, capture_output=True, text=True)
    return subprocess.run(cmd, timeout=timeout, **kw)


def flat(cfg, prefix=""):
    """A nested config as {dotted key: value}; an empty mapping is a value (`lin_vel: {}` switches a term on)."""
    out = {}
    for key, value in cfg.items():
        path = f"{prefix}{key}"
        if isinstance(value, dict) and value:
            out |= flat(value, path + ".")
        else:
            out[path] = value
    return out
