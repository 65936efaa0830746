"""N Bez robots stepped by MuJoCo Warp (`sim.backend=warp`), behind BezSim's interface.

The state arrays bezlab reads and writes (qpos, qvel, ctrl, mocap_pos, site_xpos, xpos, xquat,
actuator_force) are (N, ...) float32 numpy arrays as in `BezSim`. On warp's CPU device they are
views of warp's own memory (no copy); on a GPU they are pinned host copies, uploaded before each
control step and downloaded after it, so that the numpy env above runs unchanged. The engine's
own stepping (`physics_step`) stays on the device: a CUDA graph of the sub-steps on a GPU.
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
READ = ("qpos", "qvel", "site_xpos", "xpos", "xquat", "actuator_force")  # what it reads after
# model fields that set_const recomputes from masses and inertias: per robot once those are
INERTIA_DERIVED = ("body_subtreemass", "body_invweight0", "dof_invweight0", "actuator_acc0")


def default_device() -> str:
    """cuda when warp sees a GPU, else warp's CPU device (slow: for tests)."""
    return "cuda" if wp.is_cuda_available() else "cpu"


class WarpSim(RobotLayout):
    """MuJoCo Warp's model and data for N worlds; the arrays bezlab uses are (N, ...) numpy."""

    backend = "warp"

    def __init__(self, model: mujoco.MjModel, num_envs: int, substeps: int, device: str | None = None):
        super().__init__(model, num_envs, substeps)
        wp.config.quiet = True  # no line per compiled module
        self.device = wp.get_device(device or default_device())
        # start every world standing: MuJoCo's qpos0 has the robot inside the floor, which
        # overflows the contact buffers on the first step
        start = mujoco.MjData(model)
        start.qpos[:] = self.ready_qpos
        mujoco.mj_forward(model, start)
        with wp.ScopedDevice(self.device):
            self.mw = mjw.put_model(model)
            self.dw = mjw.put_data(model, start, nworld=num_envs, nconmax=NCONMAX, njmax=NJMAX)
            self._reset_mask = wp.zeros(num_envs, dtype=bool)
        self._pairs: dict[str, tuple] = {}  # field -> (device array, host array) on a GPU
        for name in (*WRITTEN, *READ):
            setattr(self, name, self._host(name, getattr(self.dw, name)))
        # torch views of warp's memory on its device, for the checks done there
        self._torch = {k: wp.to_torch(getattr(self.dw, k)) for k in ("qpos", "qvel", "qacc")}
        self._overflow = wp.to_torch(self.dw.overflow)
        self._mask = wp.to_torch(self._reset_mask)
        self._expanded: dict[str, np.ndarray] = {}  # model field -> its per-world host array
        self._model_pending: list[str] = []  # expanded model fields written on the host since the last upload
        self._graph = None  # the captured sub-steps (CUDA only)
        self._eager_steps = 0

    # ------------------------------------------------------------ host <-> device
    def _host(self, name: str, array):
        if self.device.is_cpu:
            return array.numpy()  # a view: warp's CPU arrays are plain host memory
        host = wp.empty(array.shape, dtype=array.dtype, device="cpu", pinned=True)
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

    def step(self) -> np.ndarray:
        """Advance every robot one control step; return the ids whose physics went bad: a
        non-finite qpos/qvel, a |qacc| over MuJoCo's limit, or a contact/constraint overflow."""
        self.steps += 1
        self._flush_model()
        self._upload(WRITTEN)
        self.physics_step()
        self._download(READ)
        return self._unstable()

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
        self._mask.zero_()
        self._mask[torch.as_tensor(ids, device=self._mask.device)] = True
        with wp.ScopedDevice(self.device):
            mjw.reset_data(self.mw, self.dw, reset=self._reset_mask)
            self.qpos[ids] = qpos
            self.qvel[ids] = qvel
            self._upload(("qpos", "qvel"))
            mjw.kinematics(self.mw, self.dw)
            self._download(("site_xpos",))
            lowest = self.site_xpos[ids][:, self.corner_sites, 2].min(axis=1)
            self.qpos[ids, self.root_qpos + 2] -= lowest - 1e-4
            self._upload(("qpos",))
            mjw.forward(self.mw, self.dw)
        self._download(READ)
        # reset_data gave the reset worlds MuJoCo's defaults (ctrl 0, mocap at its body): as the
        # C backend's reset, which the env then overwrites
        self._download(("ctrl", "mocap_pos"))

    # ------------------------------------------------------------ per-robot model fields
    def expand(self, name: str) -> np.ndarray:
        """Model field `name` per world [N, ...], writable (`opt.gravity` for an option). The
        first call gives the field a row per world (it had one row shared by all)."""
        owner, field = (self.mw.opt, name[4:]) if name.startswith("opt.") else (self.mw, name)
        array = getattr(owner, field)
        if array.shape[0] != self.num_envs:
            tiled = np.repeat(array.numpy(), self.num_envs, axis=0)
            array = wp.array(tiled, dtype=array.dtype, device=self.device)
            setattr(owner, field, array)
            self._graph = None  # a captured graph holds the old array's address
            self._pairs.pop(name, None)
            self._expanded[name] = self._host(name, array)
        if name in self._pairs:  # on a GPU the caller writes the host copy: upload it before the physics runs
            self._model_pending.append(name)
        return self._expanded[name]

    def expanded(self, name: str) -> np.ndarray | None:
        """The per-world values of model field `name` as the engine holds them, or None if shared."""
        owner, field = (self.mw.opt, name[4:]) if name.startswith("opt.") else (self.mw, name)
        array = getattr(owner, field)
        return array.numpy() if array.shape[0] == self.num_envs else None

    def set_const(self, ids: np.ndarray) -> None:
        """Recompute the constants derived from masses and inertias (of every world: warp's
        set_const has no per-world mask)."""
        for name in INERTIA_DERIVED:  # set_const writes them per world only once they are
            self.expand(name)
        self._flush_model()
        with wp.ScopedDevice(self.device):
            mjw.set_const(self.mw, self.dw)
        self._download(READ)
