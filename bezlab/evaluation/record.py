"""Reference clips Bez can really perform: recorded from a policy in the physics, kept only if
played back through the physics they fly, land and stay up.

    bezlab-record checkpoint=<run dir or checkpoint> out=hop.npz robots=16 seconds=5

runs the policy deterministically on `robots` attempts, keeps the attempt with the most flight
phases among those that never fell, and writes it as a `MotionClip` (root pose and joint angles
at the control rate) with, beside the clip's own fields, the joint targets the servos received
(`servo_target` [T-1, 18]) and the exact start state (`start_qpos`, `start_qvel`). `playback`
sends those targets to a fresh simulation of the same physics profile, open loop, from that state:
the proof that the motion is within Bez's servos, not only a kinematic path.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from torchrl.envs.utils import ExplorationType, set_exploration_type

from bezlab.motion.clip import MotionClip, clip_file, load_clip

PLAYBACK_KEYS = ("servo_target", "start_qpos", "start_qvel")


def flight_phases(in_air: np.ndarray) -> int:
    """Number of flight phases (runs of True) in a per-step `in_air` series."""
    in_air = np.asarray(in_air, dtype=bool)
    return int((in_air[1:] & ~in_air[:-1]).sum() + in_air[0]) if len(in_air) else 0


@torch.no_grad()
def record_attempts(env, policy, steps: int) -> dict[str, np.ndarray]:
    """Every robot's deterministic attempt of `steps` control steps: qpos [T+1, N, nq], qvel0
    [N, nv], servo targets [T, N, 18], in_air [T, N], fell [N] (below the fall height, or the
    episode ended before `steps`), unstable [N]."""
    sim, n = env.sim, env.num_envs
    td = env.reset()
    qpos, targets, in_air = [sim.qpos.copy()], [], []
    qvel0 = sim.qvel.copy()
    alive = np.ones(n, dtype=bool)
    unstable = np.zeros(n, dtype=bool)
    with set_exploration_type(ExplorationType.DETERMINISTIC):
        for t in range(steps):
            td["action"] = policy(td)["action"]
            out = env.step(td)
            nxt = out["next"]
            # the targets this step held (read after it: the env writes ctrl before stepping)
            targets.append(sim.ctrl[:, sim.actuators].copy())
            qpos.append(sim.qpos.copy())
            in_air.append((~env.state.feet_down.any(-1)).numpy())  # neither foot down
            unstable |= alive & nxt["unstable"].squeeze(-1).numpy()
            low = env.state.torso_pos[:, 2].numpy() < env.fall_height
            # a robot whose episode ended (a fall term, or its time limit before `steps`) stops counting
            ended = nxt["terminated"].squeeze(-1).numpy() | (nxt["truncated"].squeeze(-1).numpy() & (t < steps - 1))
            alive &= ~(ended | low)
            td = env.step_mdp(out)
    return {"qpos": np.stack(qpos), "qvel0": qvel0, "targets": np.stack(targets), "in_air": np.stack(in_air),
            "fell": ~alive, "unstable": unstable}


def clip_of(attempts: dict, robot: int, sim, fps: float, name: str, meta: dict
            ) -> tuple[MotionClip, dict[str, np.ndarray]]:
    """Robot `robot`'s attempt as a MotionClip, and its playback arrays (PLAYBACK_KEYS)."""
    q = attempts["qpos"][:, robot]
    r = sim.root_qpos
    clip = MotionClip(fps=fps, root_pos=q[:, r:r + 3], root_quat=q[:, r + 3:r + 7],
                      joint_pos=q[:, sim.joint_qpos], name=name, meta=dict(meta))
    return clip, {"servo_target": attempts["targets"][:, robot], "start_qpos": q[0],
                  "start_qvel": attempts["qvel0"][robot]}


def playback_arrays(name_or_path: str | Path) -> dict[str, np.ndarray]:
    """The servo targets and start state stored with a recorded clip (built-in name or path)."""
    p = clip_file(name_or_path)
    with np.load(p, allow_pickle=False) as z:
        missing = [k for k in PLAYBACK_KEYS if k not in z]
        if missing:
            raise ValueError(f"{p} has no playback arrays {missing}: it was not recorded from the physics")
        return {k: z[k] for k in PLAYBACK_KEYS}


def playback(name_or_path: str | Path) -> dict[str, float]:
    """`replay` of a recorded clip file (built-in name or path) with its stored playback arrays."""
    return replay(load_clip(name_or_path), playback_arrays(name_or_path))


def replay(clip: MotionClip, arrays: dict[str, np.ndarray]) -> dict[str, float]:
    """Send a recorded clip's servo targets, open loop, to a fresh simulation of the physics it
    was recorded in, from its start state: flights, rise, whether it fell, how far the joints
    strayed from the clip (rad, mean and max over the clip) and, with a ball, how far it went."""
    from bezlab.envs.factory import make_env

    env = make_env(clip.meta["task"], 1, overrides=list(clip.meta.get("overrides", [])), seed=0)
    sim = env.sim
    sim.reset(np.array([0]), arrays["start_qpos"][None], arrays["start_qvel"][None])
    in_air, z, joint_err = [], [], []
    for t, target in enumerate(arrays["servo_target"]):
        sim.ctrl[0, sim.actuators] = target
        sim.step()
        in_air.append(bool((sim.site_xpos[0, sim.corner_sites, 2] >= env.contact_height).all()))
        z.append(float(sim.qpos[0, sim.root_qpos + 2]))
        joint_err.append(np.abs(sim.qpos[0, sim.joint_qpos] - clip.joint_pos[t + 1]))
    z = np.array(z)
    err = np.array(joint_err)
    ball = {}
    if sim.has_ball:  # a kick's proof is also where the ball went
        b = sim.ball_qpos
        ball = {"ball_travel_m": float(np.linalg.norm(sim.qpos[0, b:b + 2] - arrays["start_qpos"][b:b + 2]))}
    return {**ball, "flights": flight_phases(np.array(in_air)), "rise_m": float(z.max() - arrays["start_qpos"][sim.root_qpos + 2]),
            "fell": bool((z < env.fall_height).any()), "joint_error_mean": float(err.mean()),
            "joint_error_max": float(err.max()), "seconds": len(z) * sim.control_dt}


def record(checkpoint: str, out: str | Path, robots: int = 16, seconds: float = 5.0, seed: int = 0,
           overrides: list[str] = (), name: str | None = None, min_flights: int = 1) -> tuple[Path, dict]:
    """Record the policy's best standing attempt (most flights, never fell) as a clip at `out`,
    after proving it by `playback`; a ValueError says why when no attempt or playback qualifies."""
    from bezlab.evaluation.policy import load_policy, profile_of

    env, actor, cfg = load_policy(checkpoint, robots, list(overrides), seed)
    profile = profile_of(cfg)
    if "+changes" in profile:
        raise ValueError(f"the policy's physics ({profile}) is not a named profile, so a playback could "
                         "not rebuild it; record it with robot=/sim= profiles only")
    steps = int(round(seconds / env.sim.control_dt))
    att = record_attempts(env, actor, steps)
    flights = np.array([flight_phases(att["in_air"][:, i]) for i in range(robots)])
    ok = ~att["fell"] & ~att["unstable"]
    if not ok.any():
        raise ValueError(f"every one of the {robots} attempts fell or went unstable: nothing to record")
    robot = int(np.flatnonzero(ok)[np.argmax(flights[ok])])
    meta = {"made_by": "recorded from a policy in the physics (bezlab.evaluation.record)",
            "recorded_in": profile,  # the validator judges it with recorded_tolerances()
            "source": str(checkpoint), "task": str(cfg.task.name), "profile": profile,
            "overrides": profile.split(), "seed": seed, "robot": robot, "attempts": robots,
            "attempts_standing": int(ok.sum()), "flights": int(flights[robot])}
    clip, arrays = clip_of(att, robot, env.sim, 1.0 / env.sim.control_dt, name or Path(out).stem, meta)
    proof = replay(clip, arrays)  # proved before anything is written
    if proof["fell"] or proof["flights"] < min_flights:
        raise ValueError(f"the recorded attempt does not hold up when played back: {proof}")
    clip.meta["playback"] = proof
    return clip.save(out, extra=arrays), proof

