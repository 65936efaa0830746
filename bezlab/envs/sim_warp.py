"""N Bez robots stepped by MuJoCo Warp (`sim.backend=warp`), behind BezSim's interface.

Everything the env reads and writes stays on warp's device: `tensors` are torch views of warp's
own arrays (`wp.to_torch`, zero copy), float32, on `cuda` when warp sees a GPU and on the CPU
otherwise; resets, pushes, the stability check and the per-world model fields of domain
randomisation are torch or warp operations there. On a GPU, torch's stream and warp's wait for
each other's work around every engine call (GPU-side, no host sync), so the env's torch ops and
the engine's kernels run in order; the sub-steps run as one CUDA graph (`physics_step`). The
numpy attributes (`sim.qpos`, ...) are views on the CPU and downloaded copies on a GPU: for
readers off the hot path only.
"""

from __future__ import annotations

import contextlib

import mujoco
import numpy as np
import torch

try:
    import mujoco_warp as mjw
    import warp as wp
except ImportError as err:  # the optional `gpu` extra
    raise ImportError('sim.backend=warp needs mujoco_warp: pip install -e ".[gpu]"') from err

from bezlab.envs.sim import FIELDS, RobotLayout, Tensors

# MuJoCo's mjMAXVAL: a |qacc| above it is what its bad-qacc warning flags in the C engine
MAX_QACC = 1e10
# contacts and constraint rows allocated per robot: a fallen Bez touches the floor with about 20
# geoms, 4 rows per pyramidal contact plus joint limits; a world over them is flagged unstable
NCONMAX, NJMAX = 64, 320
# model fields that set_const recomputes from masses and inertias: per robot once those are
INERTIA_DERIVED = ("body_subtreemass", "body_invweight0", "dof_invweight0", "actuator_acc0")


def default_device() -> str:
    """cuda when warp sees a GPU, else warp's CPU device (slow: for tests)."""
    return "cuda" if wp.is_cuda_available() else "cpu"


def torch_device(device: str | None = None) -> torch.device:
    """The torch device of warp's `device` (default: `default_device()`), e.g. cuda:0."""
    return torch.device(wp.device_to_torch(wp.get_device(device or default_device())))


class HostArray:
    """A data field as numpy: warp's memory itself on the CPU, a downloaded copy on a GPU."""

    def __set_name__(self, owner, name: str) -> None:
        self.name = name

    def __get__(self, sim, owner=None):
        return self if sim is None else getattr(sim.dw, self.name).numpy()


class WarpSim(RobotLayout):
    """MuJoCo Warp's model and data for N worlds; `tensors` are float32 views on its device."""

    backend = "warp"
    dtype = torch.float32
    qpos, qvel, ctrl, mocap_pos, site_xpos, xpos, xquat, actuator_force, subtree_com = (HostArray() for _ in FIELDS)

    def __init__(self, model: mujoco.MjModel, num_envs: int, substeps: int, device: str | None = None):
        wp.config.quiet = True  # no line per compiled module
        self.wp_device = wp.get_device(device or default_device())
        super().__init__(model, num_envs, substeps, torch_device(device))
        # start every world standing: MuJoCo's qpos0 has the robot inside the floor, which
        # overflows the contact buffers on the first step
        start = mujoco.MjData(model)
        start.qpos[:] = self.ready_qpos
        mujoco.mj_forward(model, start)
        with self._on_device():
            self.mw = mjw.put_model(model)
            self.dw = mjw.put_data(model, start, nworld=num_envs, nconmax=NCONMAX, njmax=NJMAX)
            self._reset_mask = wp.zeros(num_envs, dtype=bool)
        self.tensors = Tensors(**{k: wp.to_torch(getattr(self.dw, k)) for k in FIELDS})
        self._qacc, self._overflow = wp.to_torch(self.dw.qacc), wp.to_torch(self.dw.overflow)
        self._mask = wp.to_torch(self._reset_mask)
        mocap_bodies = np.flatnonzero(model.body_mocapid >= 0)
        self._mocap_pos0 = torch.as_tensor(model.body_pos[mocap_bodies[np.argsort(model.body_mocapid[mocap_bodies])]],
                                           dtype=self.dtype, device=self.device)
        self._expanded: dict[str, torch.Tensor] = {}  # model field -> its per-world view
        self._graph = None  # the captured sub-steps (CUDA only)
        self._eager_steps = 0

    @contextlib.contextmanager
    def _on_device(self):
        """Warp's device; on a GPU, warp's stream waits for torch's work before the block and
        torch's stream for warp's after it: GPU-side waits (no host sync), so the env's torch
        ops and the engine's kernels run in order. Warp keeps its own stream, on which a CUDA
        graph can be captured (torch's default stream is the legacy one, which cannot)."""
        with wp.ScopedDevice(self.wp_device):
            if not self.wp_device.is_cuda:
                yield
                return
            on_torch = wp.stream_from_torch(torch.cuda.current_stream(self.device))
            on_warp = wp.get_stream(self.wp_device)
            on_warp.wait_stream(on_torch)
            yield
            on_torch.wait_stream(on_warp)

    # ------------------------------------------------------------ stepping
    def physics_step(self) -> None:
        """The engine's stepping alone, one control step of every world: the benchmarks' limit."""
        with self._on_device():
            # capture once the first eager call has compiled and loaded the kernels
            if self._graph is None and self.wp_device.is_cuda and self._eager_steps:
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
        wp.synchronize_device(self.wp_device)

    def step(self) -> torch.Tensor:
        """Advance every robot one control step; return the ids whose physics went bad: a
        non-finite qpos/qvel, a |qacc| over MuJoCo's limit, or a contact/constraint overflow."""
        self.steps += 1
        self.physics_step()
        t = self.tensors
        ok = (torch.isfinite(t.qpos).all(1) & torch.isfinite(t.qvel).all(1)
              & (self._qacc.abs() <= MAX_QACC).all(1) & (self._overflow == 0))  # NaN fails <=
        if bool(ok.all()):  # one sync in the common case
            return self.no_ids
        return (~ok).nonzero()[:, 0]

    def reset(self, ids, qpos, qvel) -> None:
        """Reset robots `ids` to the given state [n, nq] / [n, nv], with feet placed on the floor.
        The kinematics and forward passes run over all worlds (warp has no per-world mask for
        them): the others' derived fields are then those of their current qpos."""
        self.steps += 1
        ids, t = self._ids(ids), self.tensors
        on = dict(dtype=self.dtype, device=self.device)
        self._mask.zero_()
        self._mask[ids] = True
        with self._on_device():
            mjw.reset_data(self.mw, self.dw, reset=self._reset_mask)
            # reset_data gave the reset worlds MuJoCo's defaults, as the C backend's reset does
            # (the env then writes its own ctrl and mocap targets)
            t.ctrl[ids] = 0.0
            t.mocap_pos[ids] = self._mocap_pos0
            t.qpos[ids] = torch.as_tensor(qpos, **on)
            t.qvel[ids] = torch.as_tensor(qvel, **on)
            mjw.kinematics(self.mw, self.dw)
            lowest = t.site_xpos[ids][:, self.idx.corner_sites, 2].amin(1)
            t.qpos[ids, self.root_qpos + 2] -= lowest - 1e-4
            mjw.forward(self.mw, self.dw)

    # ------------------------------------------------------------ per-robot model fields
    def expand(self, name: str) -> torch.Tensor:
        """Model field `name` per world [N, ...], a writable view (`opt.gravity` for an option).
        The first call gives the field a row per world (it had one row shared by all)."""
        if name not in self._expanded:
            owner, field = self._owner(name)
            array = getattr(owner, field)
            if array.shape[0] != self.num_envs:  # one row shared by all worlds: one per world
                with self._on_device():
                    array = wp.array(np.repeat(array.numpy(), self.num_envs, axis=0), dtype=array.dtype)
                setattr(owner, field, array)
                self._graph = None  # a captured graph holds the old array's address
            self._expanded[name] = wp.to_torch(array)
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

    def set_const(self, ids) -> None:
        """Recompute the constants derived from masses and inertias (of every world: warp's
        set_const has no per-world mask)."""
        for name in INERTIA_DERIVED:  # set_const writes them per world only once they are
            self.expand(name)
        with self._on_device():
            mjw.set_const(self.mw, self.dw)
