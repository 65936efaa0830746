"""N Bez robots stepped by MuJoCo Warp (`sim.backend=warp`), behind BezSim's interface.

The state arrays bezlab reads and writes (qpos, qvel, ctrl, mocap_pos, site_xpos, xpos, xquat,
actuator_force, subtree_com) are (N, ...) float32 numpy arrays as in `BezSim`. On warp's CPU device they are
views of warp's own memory (no copy); on a GPU they are pinned host copies, so that the numpy env
above runs unchanged: the state the env writes is uploaded before each control step, qpos and
qvel are downloaded after it, and the derived fields (site_xpos, xpos, xquat, actuator_force)
only when first read in that step. The engine's own stepping (`physics_step`) stays on the
device: a CUDA graph of the sub-steps on a GPU.
"""

from __future__ import annotations

import mujoco
import numpy as np
import torch

try:
    import mujoco_warp as mjw
    import warp as wp
except ImportError as err:  # the optional `gpu` extra
    raise ImportError('sim.backend=warp needs mujoco_warp: pip install -e ".[gpu]"') from err

from bezlab.envs.sim import NO_IDS, RobotLayout

# MuJoCo's mjMAXVAL: a |qacc| above it is what its bad-qacc warning flags in the C engine
MAX_QACC = 1e10
# contacts and constraint rows allocated per robot: a fallen Bez touches the floor with about 20
# geoms, 4 rows per pyramidal contact plus joint limits; a world over them is flagged unstable
NCONMAX, NJMAX = 64, 320
WRITTEN = ("qpos", "qvel", "ctrl", "mocap_pos")  # what the env writes between steps
STATE = ("qpos", "qvel")  # what it reads after every step
DERIVED = ("site_xpos", "xpos", "xquat", "actuator_force", "subtree_com")  # what terms and the recorder read, copied on demand
# model fields that set_const recomputes from masses and inertias: per robot once those are
INERTIA_DERIVED = ("body_subtreemass", "body_invweight0", "dof_invweight0", "actuator_acc0")


def default_device() -> str:
    """cuda when warp sees a GPU, else warp's CPU device (slow: for tests)."""
    return "cuda" if wp.is_cuda_available() else "cpu"


class Derived:
    """A derived field of the data as a host array, downloaded on its first read after a step."""

    def __set_name__(self, owner, name: str) -> None:
        self.name = name

    def __get__(self, sim, owner=None):
        if sim is None:
            return self
        if self.name not in sim._fresh:
            sim._download((self.name,))
            sim._fresh.add(self.name)
        return sim._hosts[self.name]


class WarpSim(RobotLayout):
    """MuJoCo Warp's model and data for N worlds; the arrays bezlab uses are (N, ...) numpy.

    `host_copies` (default: on a GPU) keeps host copies of the arrays and syncs them; on warp's
    CPU device the arrays are warp's own unless it is set (the tests check the copies so)."""

    backend = "warp"
    site_xpos, xpos, xquat, actuator_force, subtree_com = Derived(), Derived(), Derived(), Derived(), Derived()

    def __init__(self, model: mujoco.MjModel, num_envs: int, substeps: int, device: str | None = None,
                 host_copies: bool | None = None):
        super().__init__(model, num_envs, substeps)
        wp.config.quiet = True  # no line per compiled module
        self.device = wp.get_device(device or default_device())
        self.host_copies = self.device.is_cuda if host_copies is None else bool(host_copies)
        if self.device.is_cuda and not self.host_copies:
            raise ValueError("WarpSim on a GPU needs host_copies: the env reads numpy arrays")
        # start every world standing: MuJoCo's qpos0 has the robot inside the floor, which
        # overflows the contact buffers on the first step
        start = mujoco.MjData(model)
        start.qpos[:] = self.ready_qpos
        mujoco.mj_forward(model, start)
        with wp.ScopedDevice(self.device):
            self.mw = mjw.put_model(model)
            self.dw = mjw.put_data(model, start, nworld=num_envs, nconmax=NCONMAX, njmax=NJMAX)
            self._reset_mask = wp.zeros(num_envs, dtype=bool)
        self._pairs: dict[str, tuple] = {}  # field -> (device array, host array) with host copies
        self._hosts = {name: self._host(name, getattr(self.dw, name)) for name in (*WRITTEN, *DERIVED)}
        self.qpos, self.qvel, self.ctrl, self.mocap_pos = (self._hosts[k] for k in WRITTEN)
        self._fresh = set(DERIVED)  # the derived fields whose host copy is current
        mocap_bodies = np.flatnonzero(model.body_mocapid >= 0)
        self._mocap_pos0 = model.body_pos[mocap_bodies[np.argsort(model.body_mocapid[mocap_bodies])]]
        # torch views of warp's memory on its device, for the checks done there
        self._torch = {k: wp.to_torch(getattr(self.dw, k)) for k in ("qpos", "qvel", "qacc")}
        self._overflow = wp.to_torch(self.dw.overflow)
        self._mask = self._host("reset_mask", self._reset_mask)  # written on the host: no torch/warp stream race
        self._expanded: dict[str, np.ndarray] = {}  # model field -> its per-world host array
        self._model_pending: list[str] = []  # expanded model fields written on the host since the last upload
        self._graph = None  # the captured sub-steps (CUDA only)
        self._eager_steps = 0

    # ------------------------------------------------------------ host <-> device
    def _host(self, name: str, array):
        if not self.host_copies:
            return array.numpy()  # a view: warp's CPU arrays are plain host memory
        host = wp.empty(array.shape, dtype=array.dtype, device="cpu", pinned=self.device.is_cuda)
        wp.copy(host, array)
        self._pairs[name] = (array, host)
        return host.numpy()

    def _upload(self, names) -> None:
        for name in names:
            if name in self._pairs:
                dev, host = self._pairs[name]
                wp.copy(dev, host)

    def _download(self, names) -> None:
        for name in names:
            if name in self._pairs:
                dev, host = self._pairs[name]
                wp.copy(host, dev)
        if self._pairs:
            wp.synchronize_device(self.device)

    def _flush_model(self) -> None:
        self._upload(self._model_pending)
        self._model_pending.clear()

    # ------------------------------------------------------------ stepping
    def physics_step(self) -> None:
        """The engine's stepping alone, one control step of every world: the benchmarks' limit."""
        with wp.ScopedDevice(self.device):
            # capture once the first eager call has compiled and loaded the kernels
            if self._graph is None and self.device.is_cuda and self._eager_steps:
                with wp.ScopedCapture() as capture:  # records the launches, does not run them
                    for _ in range(self.substeps):
                        mjw.step(self.mw, self.dw)
                self._graph = capture.graph
            if self._graph is not None:
                wp.capture_launch(self._graph)
                return
            for _ in range(self.substeps):
                mjw.step(self.mw, self.dw)
            self._eager_steps += 1

    def synchronize(self) -> None:
        """Wait for the device's queued work (timings: GPU launches return before they run)."""
        wp.synchronize_device(self.device)

    def step(self) -> np.ndarray:
        """Advance every robot one control step; return the ids whose physics went bad: a
        non-finite qpos/qvel, a |qacc| over MuJoCo's limit, or a contact/constraint overflow."""
        self.steps += 1
        self._flush_model()
        self._upload(WRITTEN)
        self.physics_step()
        self._stepped()
        return self._unstable()

    def _stepped(self) -> None:
        """After the engine ran: the state comes back now, the derived fields when read."""
        self._download(STATE)
        if self._pairs:
            self._fresh.clear()

    def _unstable(self) -> np.ndarray:
        t = self._torch
        ok = (torch.isfinite(t["qpos"]).all(1) & torch.isfinite(t["qvel"]).all(1)
              & (t["qacc"].abs() <= MAX_QACC).all(1) & (self._overflow == 0))  # NaN fails <=
        if bool(ok.all()):  # one sync in the common case
            return NO_IDS
        return (~ok).nonzero()[:, 0].cpu().numpy()

    def push(self, ids: np.ndarray, velocity_xy: np.ndarray) -> None:
        """Add a horizontal velocity [n, 2] (m/s, world frame) to the torsos of robots `ids`: a shove."""
        self.qvel[ids, self.root_dof:self.root_dof + 2] += velocity_xy

    def reset(self, ids: np.ndarray, qpos: np.ndarray, qvel: np.ndarray) -> None:
        """Reset robots `ids` to the given state, with feet placed on the floor. The kinematics
        and forward passes run over all worlds (warp has no per-world mask for them): the
        others' derived fields are then those of their current qpos."""
        self.steps += 1
        self._flush_model()
        self._mask[:] = False
        self._mask[ids] = True
        with wp.ScopedDevice(self.device):
            self._upload((*WRITTEN, "reset_mask"))  # the device gets what the env wrote since the last step
            mjw.reset_data(self.mw, self.dw, reset=self._reset_mask)
            # reset_data gave the reset worlds MuJoCo's defaults, as the C backend's reset does:
            # the host copies follow (the env then writes its own ctrl and mocap targets)
            self.ctrl[ids] = 0.0
            self.mocap_pos[ids] = self._mocap_pos0
            self.qpos[ids] = qpos
            self.qvel[ids] = qvel
            self._upload(("qpos", "qvel"))
            mjw.kinematics(self.mw, self.dw)
            self._fresh.discard("site_xpos")
            lowest = self.site_xpos[ids][:, self.corner_sites, 2].min(axis=1)
            self.qpos[ids, self.root_qpos + 2] -= lowest - 1e-4
            self._upload(("qpos",))
            mjw.forward(self.mw, self.dw)
        self._stepped()

    # ------------------------------------------------------------ per-robot model fields
    def expand(self, name: str) -> np.ndarray:
        """Model field `name` per world [N, ...], writable (`opt.gravity` for an option). The
        first call gives the field a row per world (it had one row shared by all)."""
        if name not in self._expanded:
            owner, field = self._owner(name)
            array = getattr(owner, field)
            if array.shape[0] != self.num_envs:  # one row shared by all worlds: one per world
                tiled = np.repeat(array.numpy(), self.num_envs, axis=0)
                array = wp.array(tiled, dtype=array.dtype, device=self.device)
                setattr(owner, field, array)
                self._graph = None  # a captured graph holds the old array's address
            self._expanded[name] = self._host(name, array)
        if name in self._pairs:  # on a GPU the caller writes the host copy: upload it before the physics runs
            self._model_pending.append(name)
        return self._expanded[name]

    def expanded(self, name: str) -> np.ndarray | None:
        """The per-world values of model field `name` as the engine holds them, or None if shared."""
        if name not in self._expanded:
            return None
        owner, field = self._owner(name)
        return getattr(owner, field).numpy()

    def _owner(self, name: str) -> tuple:
        """The warp struct holding model field `name` and the field's name in it."""
        return (self.mw.opt, name[4:]) if name.startswith("opt.") else (self.mw, name)

    def set_const(self, ids: np.ndarray) -> None:
        """Recompute the constants derived from masses and inertias (of every world: warp's
        set_const has no per-world mask)."""
        for name in INERTIA_DERIVED:  # set_const writes them per world only once they are
            self.expand(name)
        self._flush_model()
        with wp.ScopedDevice(self.device):
            mjw.set_const(self.mw, self.dw)
        self._stepped()
