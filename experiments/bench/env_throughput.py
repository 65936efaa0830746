"""Env steps/s of BezEnv beside MuJoCo's own stepping of the same model, in the same run.

    python experiments/bench/env_throughput.py [--seconds 3] [--sizes 1 64 256] [--memory 256 4096]
                                               [--task walk_thesis] [--free-terms] [--backend warp]

For each N: the physics-only limit is the engine's own stepping of the env's compiled model (same
timestep, sub-steps, threads), with the ready-pose targets held: `mujoco.batch.Batch.step(nstep=
substeps)` for `--backend c`, `mujoco_warp.step` x substeps on the same warp Model and Data (a
CUDA graph on a GPU) for `--backend warp`, whose default sizes are N = 1024, 4096, 8192 on a GPU
and 8 on warp's CPU device (`--num-envs` is `--sizes`). The env
figure is `BezEnv.step` with zero actions (TorchRL's step, observation, reward and done terms
included). The ratio env/physics is the overhead the env adds. The floor column is the same loop
on the smallest TorchRL env that steps the same batch (joint targets in, zeros out): what TorchRL's
`step`/`step_mdp` and a TensorDict cost by themselves, the best ratio any EnvBase could reach here
(with warp, plus the stability check every step needs: `WarpSim.step`).
Peak memory is the resident-set high-water mark of a fresh process that builds the env and steps it.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time

import numpy as np
import torch
from tensordict import TensorDict
from torchrl.data import Composite, Unbounded
from torchrl.envs import EnvBase


class FloorEnv(EnvBase):
    """The least a TorchRL env can do with the batch: write the targets, step, return zeros."""

    batch_locked = True

    def __init__(self, env):
        super().__init__(batch_size=env.batch_size, device=env.device)
        self._run_type_checks = False
        self.sim, self.obs_dim, self.num_envs = env.sim, env.obs_dim, env.num_envs
        self.ready = torch.as_tensor(env.sim.ready_joints, dtype=env.sim.dtype, device=env.device)
        # the C batch's bare step; warp's step with the stability check the env cannot do without
        self.advance = env.sim.physics_step if env.sim.backend == "c" else env.sim.step
        n = env.num_envs
        self.observation_spec = Composite(observation=Unbounded((n, self.obs_dim)), shape=(n,))
        self.action_spec = env.action_spec.clone()
        self.reward_spec = env.reward_spec.clone()
        self.done_spec = env.done_spec.clone()

    def _output(self, reward: bool) -> TensorDict:
        n = self.batch_size[0]
        on = dict(device=self.device)
        done = torch.zeros(n, 1, dtype=torch.bool, **on)
        out = {"observation": torch.zeros(n, self.obs_dim, **on), "done": done, "terminated": done.clone(),
               "truncated": done.clone(), **({"reward": torch.zeros(n, 1, **on)} if reward else {})}
        return TensorDict._new_unsafe(out, batch_size=self.batch_size)

    def _reset(self, tensordict=None, **kwargs):
        return self._output(reward=False)

    def _step(self, tensordict):
        self.sim.tensors.ctrl.copy_(self.ready + tensordict.get("action"))
        self.advance()
        return self._output(reward=True)

    def _set_seed(self, seed):
        pass


class _Precomputed:
    """A term replaced by its value at reset: the env does everything but compute its terms."""

    def __init__(self, term, state):
        self.name, self.value = term.name, term(state)

    def __call__(self, state):
        return self.value


def precompute_terms(env) -> None:
    """--free-terms: how fast the env would be if every term cost nothing."""
    for group in ("obs_terms", "reward_terms", "term_terms"):
        setattr(env, group, [_Precomputed(t, env.state) for t in getattr(env, group)])


def physics_steps_per_s(env, seconds: float) -> float:
    step, sync = env.sim.physics_step, getattr(env.sim, "synchronize", lambda: None)
    env.reset()
    n, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        step()
        n += 1
    sync()  # a GPU runs the launches asynchronously: count them once done
    return n * env.num_envs / (time.perf_counter() - start)


def env_steps_per_s(env, seconds: float) -> float:
    """`env` is a BezEnv or a FloorEnv; its batch is reset through the BezEnv beforehand."""
    td = env.reset()
    action = torch.zeros(env.num_envs, 18, device=env.device)  # a fixed policy: the loop times the env, not the action
    td["action"] = action
    n, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        out = env.step(td)
        td = env.step_mdp(out)
        td["action"] = action
        n += 1
    getattr(env.sim, "synchronize", lambda: None)()
    return n * env.num_envs / (time.perf_counter() - start)


def peak_memory_mb(num_envs: int, overrides: list[str]) -> float:
    """Peak RSS of a child process that builds an env of `num_envs` robots and steps it 20 times."""
    code = (
        "import resource, torch, bezlab\n"
        "torch.set_num_threads(1)\n"
        f"env = bezlab.make_env('walk', {num_envs}, {overrides!r}, seed=0)\n"
        "td = env.reset()\n"
        f"for _ in range(20):\n    td['action'] = torch.zeros({num_envs}, 18); td = env.step_mdp(env.step(td))\n"
        "print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return float(out.stdout.strip().splitlines()[-1])


def warp_default_sizes() -> list[int]:
    """The issue's GPU sizes on a GPU; one small batch on warp's (slow) CPU device."""
    import warp as wp

    return [1024, 4096, 8192] if wp.is_cuda_available() else [8]


def main() -> None:
    import bezlab

    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seconds", type=float, default=6.0, help="time per N, for each side")
    parser.add_argument("--sizes", "--num-envs", type=int, nargs="+",
                        help="robots N (default 1 64 256; warp: 1024 4096 8192 on a GPU, 8 on the CPU)")
    parser.add_argument("--memory", type=int, nargs="*", help="N of the peak-memory runs (default 256 4096; warp: none)")
    parser.add_argument("--backend", choices=("c", "warp"), default="c", help="sim.backend")
    parser.add_argument("--repeats", type=int, default=6,
                        help="alternating physics/env measurements of seconds/repeats each; medians kept")
    parser.add_argument("--task", default="walk", help="task config (walk: the CPU recipe's 15 terms; "
                        "walk_thesis: the thesis's 5 observation terms and one reward)")
    parser.add_argument("--free-terms", action="store_true",
                        help="replace every term by its value at reset (a diagnostic: the cost of all but the terms)")
    parser.add_argument("--json", help="also write the figures to this file")
    args = parser.parse_args()
    torch.set_num_threads(1)  # MuJoCo's batch threads use the cores; torch would compete
    overrides = [f"sim.backend={args.backend}"]
    if args.sizes is None:
        args.sizes = [1, 64, 256] if args.backend == "c" else warp_default_sizes()
    if args.memory is None:
        args.memory = [256, 4096] if args.backend == "c" else []

    rows = []
    print(f"{'N':>6} {'physics steps/s':>16} {'env steps/s':>12} {'ratio':>6} {'floor ratio':>12}")
    for n in args.sizes:
        env = bezlab.make_env(args.task, n, overrides, seed=0)
        if args.free_terms:
            precompute_terms(env)
        floor = FloorEnv(env)
        chunk = args.seconds / args.repeats
        physics_steps_per_s(env, 0.2), env_steps_per_s(env, 0.2), env_steps_per_s(floor, 0.2)  # warm up
        # short alternating chunks, so that the machine's drifts hit all three alike
        phys_runs, env_runs, floor_runs = [], [], []
        for _ in range(args.repeats):
            phys_runs.append(physics_steps_per_s(env, chunk))
            env_runs.append(env_steps_per_s(env, chunk))
            env.reset()
            floor_runs.append(env_steps_per_s(floor, chunk))
        phys, full, bare = (float(np.median(r)) for r in (phys_runs, env_runs, floor_runs))
        rows.append({"num_envs": n, "physics_steps_per_s": phys, "env_steps_per_s": full,
                     "ratio": full / phys, "floor_steps_per_s": bare, "floor_ratio": bare / phys})
        print(f"{n:>6} {phys:>16.0f} {full:>12.0f} {full / phys:>6.2f} {bare / phys:>12.2f}")
    cfg = env.sim.model.opt
    print(f"task {args.task}: {len(env.obs_terms)} observation, {len(env.reward_terms)} reward, "
          f"{len(env.term_terms)} termination terms")
    engine = (f"{env.sim.batch.nthread} threads" if args.backend == "c"
              else f"mujoco_warp on {env.sim.device} (physics sub-steps/s = {env.sim.substeps} x steps/s)")
    print(f"model: timestep {cfg.timestep:.5f} s, {env.sim.substeps} substeps/control step, {engine}")
    mem = {}
    for n in args.memory:
        mem[n] = peak_memory_mb(n, overrides)
        print(f"peak memory at N={n}: {mem[n]:.0f} MB")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"backend": args.backend, "rows": rows, "peak_memory_mb": mem}, f, indent=2)


if __name__ == "__main__":
    main()
