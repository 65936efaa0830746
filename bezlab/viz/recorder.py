"""Rerun recordings of BezEnv rollouts: body boxes, contacts, COM and time series in one .rrd.

Open a recording with `rerun path/to/run.rrd`. Entity paths:
  world/floor, world/goal, world/ball        the field
  world/bez/<body>                           one box set per robot body, posed every step
  world/bez/foot_contacts, world/bez/com     sole corners (green: touching) and centre of mass
  plots/reward/<term>, plots/reward/total    weighted reward terms and their sum
  plots/action/<joint>                       policy actions in [-1, 1]
  plots/joints/<joint>/{target,position}     servo targets and joint angles, rad
  plots/foot_contacts/<site>                 +1 touching, -1 not
Timelines: "step", the recording's control-step count (0 at the first reset, k after k steps; it
keeps counting when an episode ends and the robot is reset), and "sim_time", step * control_dt
in seconds. Both are times of the recording, never of an episode.
"""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import mujoco
import numpy as np
import rerun as rr
import rerun.blueprint as rrb
import torch

from bezlab.robot import constants as C

LEFT, RIGHT, CENTRE = (230, 120, 60), (60, 140, 230), (190, 190, 200)
TOUCH, AIR = (40, 220, 40), (130, 130, 130)


def _xyzw(wxyz: np.ndarray) -> np.ndarray:
    """MuJoCo's (w, x, y, z) quaternions as Rerun's (x, y, z, w)."""
    return np.ascontiguousarray(wxyz[..., [1, 2, 3, 0]])


def _robot_bodies(model: mujoco.MjModel) -> dict[int, str]:
    """Body id -> name of every robot body that has a box geom (the torso's subtree)."""
    torso = model.body(C.TORSO).id
    boxed = {int(model.geom_bodyid[g]) for g in range(model.ngeom)
             if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_BOX}
    return {b: model.body(b).name for b in range(model.nbody)
            if model.body_rootid[b] == torso and b in boxed}


def _log_static(rec: rr.RecordingStream, env, bodies: dict[int, str]) -> list[str]:
    """The collision boxes of each body (in the body frame), the floor and the ball's shape."""
    m = env.sim.model
    paths = []
    for b, name in bodies.items():
        geoms = [g for g in range(m.ngeom)
                 if m.geom_bodyid[g] == b and m.geom_type[g] == mujoco.mjtGeom.mjGEOM_BOX]
        colour = LEFT if name.startswith("left") else RIGHT if name.startswith("right") else CENTRE
        path = f"world/bez/{name}"
        rec.log(path, rr.Boxes3D(half_sizes=m.geom_size[geoms], centers=m.geom_pos[geoms],
                                 quaternions=_xyzw(m.geom_quat[geoms]), colors=colour,
                                 fill_mode=rr.components.FillMode.Solid), static=True)
        paths.append(path)
    rec.log("world/floor", rr.Boxes3D(half_sizes=[[3.0, 3.0, 0.0005]], centers=[[0, 0, -0.0005]],
                                      colors=(60, 110, 60), fill_mode=rr.components.FillMode.Solid),
            static=True)
    paths.append("world/floor")
    if env.sim.has_ball:
        r = float(m.geom_size[m.geom(C.BALL).id, 0])
        rec.log("world/ball", rr.Ellipsoids3D(half_sizes=[[r, r, r]], colors=(255, 130, 0),
                                              fill_mode=rr.components.FillMode.Solid), static=True)
        paths.append("world/ball")
    return paths


def _com_view(env):
    """A (N, 3) callable giving each robot's centre of mass (the torso subtree's), on either backend."""
    t = env.sim.torso_body
    return lambda: env.sim.subtree_com[:, t]


def _blueprint(reward_names: list[str]) -> rrb.Blueprint:
    """A 3-D view of the world beside a column of time-series plots."""
    plots = rrb.Vertical(
        rrb.TimeSeriesView(origin="plots/reward", name="reward"),
        rrb.TimeSeriesView(origin="plots/joints", name="joints (target vs position)"),
        rrb.TimeSeriesView(origin="plots/action", name="action"),
        rrb.TimeSeriesView(origin="plots/foot_contacts", name="foot contacts"),
    )
    return rrb.Blueprint(rrb.Horizontal(rrb.Spatial3DView(origin="world", name="Bez"), plots,
                                        column_shares=[3, 2]), collapse_panels=True)


def _zero_policy(env):
    def policy(td):
        td["action"] = torch.zeros(env.action_spec.shape)
        return td
    return policy


def record_rollout(env, policy, path, steps: int = 600, env_index: int = 0,
                   recording_name: str = "bezlab") -> dict:
    """Run `steps` control steps from `env.reset()` and save robot `env_index` to a .rrd file.

    `policy` maps a TensorDict to one with "action" (None: zero actions, the ready pose).
    Robots that finish an episode are reset (TorchRL `maybe_reset`). Returns a summary dict.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    policy = _zero_policy(env) if policy is None else policy
    sim, i = env.sim, env_index
    bodies = _robot_bodies(sim.model)
    body_ids = list(bodies) + ([sim.model.body(C.BALL).id] if sim.has_ball else [])
    com = _com_view(env)
    names = [t.name for t in env.reward_terms]

    rec = rr.RecordingStream(recording_name)
    rec.save(path, default_blueprint=_blueprint(names))
    entities = _log_static(rec, env, bodies)

    pos, quat, corners, contact, coms, goal, qj, target = ([] for _ in range(8))
    rewards, actions = [], []
    fell = False

    def snapshot():
        s = env.state
        pos.append(sim.xpos[i, body_ids].copy())
        quat.append(sim.xquat[i, body_ids].copy())
        corners.append(sim.site_xpos[i, sim.corner_sites].copy())
        contact.append(s.foot_contact[i].numpy().copy())
        coms.append(np.array(com()[i]))
        goal.append(sim.mocap_pos[i, 0].copy())
        qj.append(s.joint_pos[i].numpy().copy())
        target.append(s.joint_target[i].numpy().copy())
        return bool(s.torso_pos[i, 2] < env.fall_height)

    with torch.no_grad():
        td = env.reset()
        snapshot()
        for _ in range(steps):
            td = policy(td)
            out = env.step(td)
            fell |= snapshot()
            nxt = out["next"]
            rewards.append([float(nxt["reward"][i, 0])]
                           + [float(nxt["reward_terms", n][i, 0]) for n in names])
            actions.append(out["action"][i].numpy().copy())
            td = env.maybe_reset(env.step_mdp(out))

    dt = sim.control_dt
    frames = np.arange(steps + 1)
    idx_all = [rr.TimeColumn("step", sequence=frames), rr.TimeColumn("sim_time", duration=frames * dt)]
    idx_step = [rr.TimeColumn("step", sequence=frames[1:]),
                rr.TimeColumn("sim_time", duration=frames[1:] * dt)]

    def send(entity, index, columns):
        rec.send_columns(entity, indexes=index, columns=columns)
        entities.append(entity)

    pos, quat = np.stack(pos), np.stack(quat)
    paths = [f"world/bez/{n}" for n in bodies.values()] + (["world/ball"] if sim.has_ball else [])
    for k, entity in enumerate(paths):
        rec.send_columns(entity, indexes=idx_all, columns=rr.Transform3D.columns(
            translation=pos[:, k], quaternion=_xyzw(quat[:, k])))
    contact, corners = np.stack(contact), np.stack(corners)
    colours = np.where(contact[..., None] > 0, TOUCH, AIR).astype(np.uint8).reshape(-1, 3)
    send("world/bez/foot_contacts", idx_all, rr.Points3D.columns(
        positions=corners.reshape(-1, 3), colors=colours).partition([8] * len(frames)))
    send("world/bez/com", idx_all, rr.Points3D.columns(positions=np.stack(coms)))
    send("world/goal", idx_all, rr.Points3D.columns(positions=np.stack(goal)))
    for k, site in enumerate(C.FOOT_CORNER_SITES):
        send(f"plots/foot_contacts/{site}", idx_all, rr.Scalars.columns(scalars=contact[:, k]))
    qj, target = np.stack(qj), np.stack(target)
    actions = np.stack(actions) if steps else np.zeros((0, C.NUM_JOINTS))
    for k, joint in enumerate(C.JOINT_NAMES):
        send(f"plots/joints/{joint}/target", idx_all, rr.Scalars.columns(scalars=target[:, k]))
        send(f"plots/joints/{joint}/position", idx_all, rr.Scalars.columns(scalars=qj[:, k]))
        send(f"plots/action/{joint}", idx_step, rr.Scalars.columns(scalars=actions[:, k]))
    rewards = np.asarray(rewards).reshape(steps, 1 + len(names))
    for k, name in enumerate(["total", *names]):
        send(f"plots/reward/{name}", idx_step, rr.Scalars.columns(scalars=rewards[:, k]))
    rec.flush()
    rec.disconnect()
    return {"path": str(path), "steps": steps, "entities": sorted(set(entities)),
            "return": float(rewards[:, 0].sum()), "fell": fell}


def read_entities(path) -> set[str]:
    """Entity paths in a .rrd recording (as logged: no leading "/", no Rerun "__" internals)."""
    chunks = rr.chunk.RrdReader(str(path)).stream().to_chunks()
    paths = {str(chunk.entity_path).lstrip("/") for chunk in chunks}
    return {p for p in paths if not p.startswith("__")}


def render_mp4(env, policy, path, steps: int = 600, env_index: int = 0, width: int = 640,
               height: int = 480) -> str:
    """Render robot `env_index` with mujoco.Renderer and encode an mp4 with the ffmpeg binary.

    Needs a GL backend (MUJOCO_GL=egl or osmesa) and ffmpeg on PATH; raises RuntimeError otherwise.
    """
    ffmpeg = shutil.which("ffmpeg")
    if ffmpeg is None:
        raise RuntimeError("render_mp4 needs the ffmpeg binary on PATH to encode the video")
    try:
        renderer = mujoco.Renderer(env.sim.model, height, width)
    except Exception as err:
        raise RuntimeError(f"mujoco.Renderer is unavailable (MUJOCO_GL={os.environ.get('MUJOCO_GL')}):"
                           f" {err}; try MUJOCO_GL=egl or MUJOCO_GL=osmesa") from err
    policy = _zero_policy(env) if policy is None else policy
    data = mujoco.MjData(env.sim.model)
    camera = mujoco.MjvCamera()
    camera.distance, camera.elevation, camera.azimuth = 1.2, -15.0, 135.0
    fps = round(1.0 / env.sim.control_dt)
    cmd = [ffmpeg, "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24",
           "-s", f"{width}x{height}", "-r", str(fps), "-i", "-", "-pix_fmt", "yuv420p", str(path)]
    proc = subprocess.Popen(cmd, stdin=subprocess.PIPE)
    with torch.no_grad():
        td = env.reset()
        for _ in range(steps):
            td = policy(td)
            out = env.step(td)
            data.qpos[:] = env.sim.qpos[env_index]
            data.mocap_pos[:] = env.sim.mocap_pos[env_index]
            mujoco.mj_forward(env.sim.model, data)
            camera.lookat[:] = data.xpos[env.sim.torso_body]
            renderer.update_scene(data, camera)
            proc.stdin.write(renderer.render().tobytes())
            td = env.maybe_reset(env.step_mdp(out))
    proc.stdin.close()
    if proc.wait() != 0:
        raise RuntimeError(f"ffmpeg failed encoding {path}")
    renderer.close()
    return str(path)
