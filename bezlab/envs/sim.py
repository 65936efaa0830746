"""N Bez robots stepped as one batch, with live views of their state.

Both engines give the env the same torch interface on their own device (`sim.device`):
`sim.tensors` holds live views of the state (qpos, qvel, ctrl, mocap_pos) and of the fields the
physics derives (site_xpos, xpos, xquat, actuator_force, subtree_com), [N, ...] in `sim.dtype`;
`sim.idx` the model's index arrays as tensors there; `step()` returns the ids of the robots whose
physics went bad as a tensor; `reset`, `push`, `expand` and `set_const` take tensors. The same
fields are numpy arrays as attributes (`sim.qpos`, ...) for the readers off the hot path
(recorders, replays, tests): views on the CPU, downloaded copies on a GPU.

`sim.backend` picks the engine: `c` (default) steps MuJoCo's C engine as a `mujoco.batch.Batch`
(`BezSim`); `warp` steps MuJoCo Warp on a GPU, or on warp's CPU device without one
(`bezlab.envs.sim_warp.WarpSim`, the optional extra `pip install -e ".[gpu]"`).
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping, Sequence

import mujoco
import mujoco.batch
import numpy as np
import torch

from bezlab.envs.terms.registry import config_number
from bezlab.robot import constants as C
from bezlab.robot.mjcf import bez_mjcf
from bezlab.robot.servo import apply_servos

SOLVERS = {"newton": mujoco.mjtSolver.mjSOL_NEWTON, "cg": mujoco.mjtSolver.mjSOL_CG,
           "pgs": mujoco.mjtSolver.mjSOL_PGS}
INTEGRATORS = {"implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
               "euler": mujoco.mjtIntegrator.mjINT_EULER, "rk4": mujoco.mjtIntegrator.mjINT_RK4,
               "implicit": mujoco.mjtIntegrator.mjINT_IMPLICIT}
# mjWARN_BADQPOS, BADQVEL, BADQACC are consecutive: a slice of the warning counters is a view
BAD_STATE_WARNINGS = slice(int(mujoco.mjtWarning.mjWARN_BADQPOS), int(mujoco.mjtWarning.mjWARN_BADQACC) + 1)
CONES = {"pyramidal": mujoco.mjtCone.mjCONE_PYRAMIDAL, "elliptic": mujoco.mjtCone.mjCONE_ELLIPTIC}
BACKENDS = ("c", "warp")
# the state and derived fields every backend exposes as `sim.tensors`
FIELDS = ("qpos", "qvel", "ctrl", "mocap_pos", "site_xpos", "xpos", "xquat", "actuator_force", "subtree_com")


def _choice(table: Mapping, value: str, field: str):
    if value not in table:
        raise ValueError(f"{field} must be one of {list(table)}, got {value!r}")
    return table[value]


def _solref(value) -> list[float]:
    if isinstance(value, str) or not isinstance(value, Sequence) or len(value) != 2:
        raise ValueError(f"sim.contact_solref must be [timeconst, dampratio], got {value!r}")
    return [config_number(x, f"sim.contact_solref[{i}]") for i, x in enumerate(value)]


def quiet_log_file() -> None:
    """Keep MuJoCo from writing MUJOCO_LOG.TXT into the working directory. Its default handler
    appends every warning there (a blown-up robot warns on each of its resets); the env already
    reports those as ("next", "unstable") and counts them, and the console still shows them.
    Set once, in C: no cost per step. A log file the user chose elsewhere is left alone."""
    cfg = mujoco.MjLogConfig.get()
    if cfg.logto_file and cfg.logfile == "MUJOCO_LOG.TXT":  # MuJoCo's default, relative to the cwd
        cfg.logto_file = False
        cfg.set()


def build_model(robot: Mapping, sim: Mapping, with_ball: bool) -> mujoco.MjModel:
    """Compile Bez with the configured feet, servos and physics options."""
    control_hz = config_number(sim["control_hz"], "sim.control_hz")
    substeps = config_number(sim["substeps"], "sim.substeps", int)
    if control_hz <= 0 or substeps < 1:
        raise ValueError(f"sim.control_hz must be > 0 and sim.substeps >= 1, got {control_hz}, {substeps}")
    xml = bez_mjcf(feet=robot["feet"], ball=with_ball, fix_bicep_mass=bool(robot["fix_bicep_mass"]),
                   fix_com_slips=bool(robot.get("fix_com_slips", True)),
                   timestep=1.0 / (control_hz * substeps),
                   floor_friction=config_number(sim["floor_friction"], "sim.floor_friction"))
    model = mujoco.MjModel.from_xml_string(xml)
    model.opt.solver = _choice(SOLVERS, sim["solver"], "sim.solver")
    model.opt.integrator = _choice(INTEGRATORS, sim["integrator"], "sim.integrator")
    model.opt.cone = _choice(CONES, sim["cone"], "sim.cone")
    model.opt.iterations = config_number(sim["iterations"], "sim.iterations", int)
    model.geom_solref[:] = _solref(sim.get("contact_solref", [0.02, 1.0]))  # every geom's contacts
    apply_servos(model, robot["servo"], powered=bool(robot.get("powered", True)))
    return model


class Tensors:
    """Live torch views of a backend's state and derived fields (`FIELDS`), [N, ...]."""

    def __init__(self, **views: torch.Tensor):
        self.__dict__.update(views)


class RobotLayout:
    """Where Bez's joints, actuators, sites and bodies sit in a compiled model (both backends),
    and what both backends do alike in torch on `device`."""

    dtype = torch.float64  # of `tensors` and the model fields `expand` gives

    def __init__(self, model: mujoco.MjModel, num_envs: int, substeps: int, device: torch.device):
        self.model, self.num_envs, self.substeps, self.device = model, num_envs, substeps, torch.device(device)
        self.control_dt = model.opt.timestep * substeps
        self.steps = 0  # control steps and resets so far: a BezState knows when its snapshot is stale
        self.joint_qpos = np.array([model.joint(j).qposadr[0] for j in C.JOINT_NAMES])
        self.joint_dof = np.array([model.joint(j).dofadr[0] for j in C.JOINT_NAMES])
        self.actuators = np.array([model.actuator(j).id for j in C.JOINT_NAMES])
        self.root_qpos = model.joint("root").qposadr[0]
        self.root_dof = model.joint("root").dofadr[0]
        self.has_ball = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, C.BALL) >= 0
        if self.has_ball:
            self.ball_qpos = model.joint("ball").qposadr[0]
            self.ball_dof = model.joint("ball").dofadr[0]
        self.corner_sites = np.array([model.site(s).id for s in C.FOOT_CORNER_SITES])
        self.head_body = model.body(C.HEAD).id
        self.torso_body = model.body(C.TORSO).id
        self.lower = model.jnt_range[[model.joint(j).id for j in C.JOINT_NAMES], 0].copy()
        self.upper = model.jnt_range[[model.joint(j).id for j in C.JOINT_NAMES], 1].copy()
        self.ready_joints = np.array(C.ready_pose_vector())
        self.ready_qpos = self._standing_qpos(self.ready_joints)
        on = dict(device=self.device)
        self.idx = Tensors(**{k: torch.as_tensor(getattr(self, k), **on)
                              for k in ("joint_qpos", "joint_dof", "actuators", "corner_sites")})
        self.no_ids = torch.zeros(0, dtype=torch.long, **on)

    def standing_start(self, n: int) -> tuple[torch.Tensor, torch.Tensor]:
        """qpos [n, nq] of the ready pose standing at the origin and qvel [n, nv] zeros, as `dtype` tensors."""
        on = dict(dtype=self.dtype, device=self.device)
        return (torch.as_tensor(self.ready_qpos, **on).repeat(n, 1), torch.zeros(n, self.model.nv, **on))

    def push(self, ids: torch.Tensor, velocity_xy: torch.Tensor) -> None:
        """Add a horizontal velocity [n, 2] (m/s, world frame) to the torsos of robots `ids`: a shove."""
        d = self.root_dof
        self.tensors.qvel[self._ids(ids), d:d + 2] += torch.as_tensor(velocity_xy, dtype=self.dtype, device=self.device)

    def _ids(self, ids) -> torch.Tensor:
        return torch.as_tensor(ids, dtype=torch.long, device=self.device).reshape(-1)

    def _standing_qpos(self, joints: np.ndarray) -> np.ndarray:
        """qpos with `joints` and the root placed so the lowest foot corner touches the floor."""
        data = mujoco.MjData(self.model)
        qpos = self.model.qpos0.copy()
        qpos[self.root_qpos:self.root_qpos + 7] = [0, 0, 0, 1, 0, 0, 0]
        qpos[self.joint_qpos] = joints
        data.qpos[:] = qpos
        mujoco.mj_kinematics(self.model, data)
        qpos[self.root_qpos + 2] = -data.site_xpos[self.corner_sites, 2].min()
        return qpos


class BezSim(RobotLayout):
    """The batch and the indices bezlab reads from it: (N, ...) numpy views of the batch, and
    `tensors`, float64 torch views of the same memory on the CPU."""

    backend = "c"

    def __init__(self, model: mujoco.MjModel, num_envs: int, substeps: int, nthread: int = 0):
        quiet_log_file()
        self.batch = mujoco.batch.Batch(model, num_envs, nthread)
        b = self.batch
        self.qpos, self.qvel, self.ctrl, self.mocap_pos = b.qpos, b.qvel, b.ctrl, b.mocap_pos
        # Derived fields are those of the last substep's forward pass (as after mj_step): one
        # substep behind qpos/qvel, which is what bezlab reads for the robot's own state.
        self.site_xpos, self.xpos, self.xquat = b.bind("site_xpos"), b.bind("xpos"), b.bind("xquat")
        self.actuator_force, self.subtree_com = b.bind("actuator_force"), b.bind("subtree_com")
        self._bad_state_warnings = b.warning[:, BAD_STATE_WARNINGS, 0]  # a view: counts per robot
        with warnings.catch_warnings():  # the derived fields' views are read-only: torch only reads them
            warnings.filterwarnings("ignore", "The given NumPy array is not writable")
            self.tensors = Tensors(**{k: torch.from_numpy(getattr(self, k)) for k in FIELDS})
        super().__init__(model, num_envs, substeps, "cpu")

    def step(self) -> torch.Tensor:
        """Advance every robot one control step; return the ids whose physics went bad: MuJoCo
        raised, or warned of a bad qpos/qvel/qacc (it then resets that data on its own)."""
        self.steps += 1
        try:
            self.batch.step(nstep=self.substeps)
        except mujoco.batch.SimulationError as err:
            return torch.from_numpy(np.union1d(err.ids, self._take_warned()).astype(np.int64))
        # one check in the common case; the counters are cleared once read, so any count is new
        return torch.from_numpy(self._take_warned()) if self._bad_state_warnings.any() else self.no_ids

    def _take_warned(self) -> np.ndarray:
        ids = np.flatnonzero(self._bad_state_warnings.any(axis=1))
        self._bad_state_warnings[ids] = 0
        return ids

    def reset(self, ids, qpos, qvel) -> None:
        """Reset robots `ids` to the given state [n, nq] / [n, nv] (tensors or arrays), with feet
        placed on the floor."""
        self.steps += 1
        ids, qpos, qvel = (np.asarray(torch.as_tensor(a).cpu()) for a in (ids, qpos, qvel))
        self.batch.reset(ids, stage=mujoco.mjtStage.mjSTAGE_NONE)
        self.qpos[ids] = qpos
        self.qvel[ids] = qvel
        self.batch.forward(ids, stage=mujoco.mjtStage.mjSTAGE_POS)
        lowest = self.site_xpos[ids][:, self.corner_sites, 2].min(axis=1)
        self.qpos[ids, self.root_qpos + 2] -= lowest - 1e-4
        self.batch.forward(ids)

    def expand(self, name: str) -> torch.Tensor:
        """Model field `name` per robot [N, ...], a writable view (`opt.gravity` for an option)."""
        return torch.from_numpy(self.batch.expand(name))

    def set_const(self, ids) -> None:
        """Recompute the constants derived from masses and inertias of robots `ids`."""
        self.batch.set_const(np.asarray(torch.as_tensor(ids)))

    def physics_step(self) -> None:
        """The engine's stepping alone, one control step of every robot: the benchmarks' limit."""
        self.batch.step(nstep=self.substeps)

