"""Run an exported bezlab policy on the robot: numpy + onnxruntime, nothing else.

This file is standalone: copy it next to `policy.onnx` and `policy.onnx.json` (written by
`bezlab-export`) onto the robot's computer (a Jetson TX2 in the thesis: python3 >= 3.6, numpy,
onnxruntime) and use it from the control loop, at the policy's `control_hz` (120 Hz):

    from robot_runner import PolicyRunner
    runner = PolicyRunner("policy.onnx")
    runner.reset()                              # at the start of every episode
    while running:                              # every 1 / runner.control_hz s
        obs = runner.observation(joint_pos=q, joint_vel=dq, gyro=w, accel=a,
                                 gravity=g, goal_dir=goal)   # the terms the policy reads
        targets = runner.step(obs)              # (18,) rad, runner.joint_names order

Units and frames (as in the simulation; see docs/onboard.md and the .json file):
joint_pos rad and joint_vel rad/s in runner.joint_names order, the URDF's joint axes and zeros
(the runner subtracts the ready pose itself); gyro rad/s and accel m/s^2 (specific force,
+9.81 on z standing still) in the torso frame, x forward, y left, z up; gravity the unit
gravity direction in the torso frame ((0, 0, -1) upright; `gravity_from_quaternion` makes it
from an orientation estimate); goal_dir a vector to the goal in the robot's heading frame
(normalised here; (1, 0) is straight ahead, (0, 1) to the left).

`python3 robot_runner.py policy.onnx` prints the layout and times `step` on this computer.
"""

import json
import os
import sys
import time

import numpy as np

FORMAT = "bezlab-onnx-policy"


def load_metadata(onnx_path, metadata_path=None):
    """The policy's description: `<onnx_path>.json`, else the copy embedded in the ONNX file."""
    path = metadata_path or onnx_path + ".json"
    if os.path.exists(path):
        with open(path) as f:
            meta = json.load(f)
    else:
        import onnxruntime as ort

        props = ort.InferenceSession(onnx_path, providers=["CPUExecutionProvider"]) \
            .get_modelmeta().custom_metadata_map
        if "bezlab" not in props:
            raise FileNotFoundError("no metadata: neither %s nor one inside %s" % (path, onnx_path))
        meta = json.loads(props["bezlab"])
    if meta.get("format") != FORMAT:
        raise ValueError("%s is not a bezlab policy description (format %r)" % (path, meta.get("format")))
    return meta


def gravity_from_quaternion(quat_wxyz):
    """Unit gravity direction in the body frame from the body's orientation in the world
    (w, x, y, z; world z up), as the simulation's projected_gravity term computes it."""
    q = np.asarray(quat_wxyz, dtype=np.float64)
    q = q / np.linalg.norm(q)
    w, u = q[0], q[1:]
    v = np.array([0.0, 0.0, -1.0])
    t = 2.0 * np.cross(u, v)
    return v - w * t + np.cross(u, t)


class PolicyRunner(object):
    """An exported policy: `observation(...)` builds its input from raw sensor readings,
    `step(obs)` gives the joint targets (rad). Holds the action history for `last_action`, and
    the servos' error history for `servo_error_history`."""

    # PolicyRunner.observation argument -> observation term names that read it
    ARGUMENTS = ("joint_pos", "joint_vel", "gyro", "accel", "gravity", "goal_dir", "ball_pos",
                 "foot_contacts", "lin_vel", "last_action")

    def __init__(self, onnx_path, metadata_path=None, providers=None, threads=1):
        import onnxruntime as ort

        self.meta = load_metadata(onnx_path, metadata_path)
        opts = ort.SessionOptions()
        opts.intra_op_num_threads = int(threads)
        opts.inter_op_num_threads = 1
        self.session = ort.InferenceSession(onnx_path, sess_options=opts,
                                            providers=providers or ["CPUExecutionProvider"])
        self.input_name = self.session.get_inputs()[0].name
        self.output_names = [o.name for o in self.session.get_outputs()]
        self.obs_dim = int(self.meta["obs_dim"])
        self.layout = self.meta["observation"]
        self.joint_names = list(self.meta["joint_names"])
        self.num_joints = len(self.joint_names)
        self.ready_pose = np.asarray(self.meta["ready_pose"], dtype=np.float32)
        self.lower = np.asarray(self.meta["joint_lower"], dtype=np.float32)
        self.upper = np.asarray(self.meta["joint_upper"], dtype=np.float32)
        self.control_hz = float(self.meta["control_hz"])
        self.lag = int(self.meta.get("last_action_lag") or 1)
        # task.action_filter_hz: the targets follow a first-order low-pass of the actions, as in
        # BezEnv._step (alpha per control step; None: the ONNX graph's targets as they are)
        self.filter_alpha = self.meta.get("action_filter_alpha")
        frozen = set(self.meta["frozen_joints"])
        self.gain = np.array([0.0 if n in frozen else float(self.meta["action_scale"]) for n in self.joint_names],
                             dtype=np.float32)
        self.terms = [t["name"] for t in self.layout]
        if sum(int(t["size"]) for t in self.layout) != self.obs_dim:
            raise ValueError("the metadata's observation sizes do not add up to obs_dim")
        self.reset()

    def reset(self):
        """Start of an episode: the action history is zero, as after a reset in simulation, the
        servos' target the ready pose and their error history empty (the first reading fills it)."""
        self._actions = [np.zeros(self.num_joints, dtype=np.float32) for _ in range(self.lag)]
        self._target = self.ready_pose.copy()
        self._errors = None  # [steps, 18] newest first, for servo_error_history
        self._pending = None  # this step's entry, kept by step()
        self._filtered = np.zeros(self.num_joints, dtype=np.float32)  # the low-passed action

    def _servo_error_history(self, term, joint_pos):
        """The servo_error_history term from the measured joint positions and the last targets
        sent: as the env keeps it, one entry per control step, filled with the first at a reset."""
        if joint_pos is None:
            raise ValueError("the policy reads servo_error_history: pass joint_pos= (rad)")
        steps, scale = int(term["size"]) // self.num_joints, float(term["params"]["scale"])
        now = (self._target - np.asarray(joint_pos, dtype=np.float32).reshape(-1)) / np.float32(scale)
        past = np.repeat(now[None], steps, axis=0) if self._errors is None else self._errors
        self._pending = np.concatenate([now[None], past[:-1]])
        return self._pending.reshape(-1)

    @property
    def last_action(self):
        """The action the next observation's last_action term holds (the env's convention:
        the one `last_action_lag` steps back)."""
        return self._actions[0]

    def observation(self, joint_pos=None, joint_vel=None, gyro=None, accel=None, gravity=None,
                    goal_dir=None, ball_pos=None, foot_contacts=None, lin_vel=None,
                    last_action=None, **extra):
        """The observation vector (obs_dim,) float32 from raw readings. Only the terms the
        policy reads are needed; the others may be given and are ignored. `last_action`
        defaults to the runner's own history. Terms unknown to this file are passed by name."""
        given = {"joint_pos": joint_pos, "joint_vel": joint_vel, "gyro": gyro, "accel": accel,
                 "gravity": gravity, "goal_dir": goal_dir, "ball_pos": ball_pos,
                 "foot_contacts": foot_contacts, "lin_vel": lin_vel, "last_action": last_action}
        wanted = set(t["argument"] for t in self.layout)
        unknown = sorted(set(extra) - wanted)
        if unknown:
            raise TypeError("unknown observation arguments %s; this policy reads %s"
                            % (unknown, [t["argument"] for t in self.layout]))
        given.update(extra)
        if given["last_action"] is None:
            given["last_action"] = self.last_action
        parts = []
        for term in self.layout:
            arg, size = term["argument"], int(term["size"])
            value = given.get(arg)
            if value is None and term["name"] == "servo_error_history":
                value = self._servo_error_history(term, joint_pos)
            if value is None:
                raise ValueError("the policy reads %s (%s): pass %s=" % (term["name"], term["units"], arg))
            value = np.asarray(value, dtype=np.float32).reshape(-1)
            if value.shape[0] != size:
                raise ValueError("%s has %d values, the policy reads %d" % (arg, value.shape[0], size))
            if term["name"] == "joint_pos":
                value = value - self.ready_pose
            elif term["name"] == "goal_dir":
                norm = float(np.linalg.norm(value))
                if not norm > 0.0:
                    raise ValueError("goal_dir must be a non-zero vector")
                value = value / np.float32(norm)
            parts.append(value)
        return np.concatenate(parts).astype(np.float32)

    def run(self, obs):
        """(joint targets, actions) for a batch of observations [B, obs_dim]; no history."""
        obs = np.asarray(obs, dtype=np.float32)
        if obs.ndim != 2 or obs.shape[1] != self.obs_dim:
            raise ValueError("observations must be [B, %d], got %s" % (self.obs_dim, obs.shape))
        if not np.isfinite(obs).all():
            raise ValueError("non-finite observation: check the sensors")
        targets, actions = self.session.run(self.output_names, {self.input_name: obs})
        return targets, actions

    def step(self, obs):
        """Joint targets (18,) rad in joint_names order for one observation (obs_dim,); the
        action is remembered for the next observation's last_action, and low-passed where the
        policy was trained with a filter. A batch [B, obs_dim] gives [B, 18] unfiltered and
        leaves the history alone."""
        obs = np.asarray(obs, dtype=np.float32)
        if obs.ndim == 2:
            return self.run(obs)[0]
        targets, actions = self.run(obs[None])
        self._actions = self._actions[1:] + [actions[0]]
        if self.filter_alpha is not None:
            self._filtered = self._filtered + np.float32(self.filter_alpha) * (actions[0] - self._filtered)
            targets = np.clip(self.ready_pose + self.gain * self._filtered, self.lower, self.upper)[None]
        self._target = targets[0].astype(np.float32)
        if self._pending is not None:
            self._errors, self._pending = self._pending, None
        return targets[0]

    def act(self, **sensors):
        """`step(observation(**sensors))`."""
        return self.step(self.observation(**sensors))


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        raise SystemExit("usage: python3 robot_runner.py policy.onnx")
    runner = PolicyRunner(argv[0])
    meta = runner.meta
    print("%s policy, obs_dim %d, %g Hz, action_scale %g, frozen %s"
          % (meta["task"], runner.obs_dim, runner.control_hz, meta["action_scale"], meta["frozen_joints"]))
    for t in runner.layout:
        print("  [%2d:%2d] %-18s %-14s %s" % (t["start"], t["stop"], t["name"], t["argument"], t["units"]))
    obs = np.zeros(runner.obs_dim, dtype=np.float32)
    times = []
    for _ in range(1000):
        start = time.perf_counter()
        runner.step(obs)
        times.append(time.perf_counter() - start)
    times = np.sort(np.asarray(times[100:]) * 1e3)
    print("step: median %.3f ms, 99th percentile %.3f ms (budget %.2f ms per control step)"
          % (np.median(times), times[int(0.99 * len(times))], 1e3 / runner.control_hz))


if __name__ == "__main__":
    main()
