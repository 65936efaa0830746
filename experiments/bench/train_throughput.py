"""Training frames/s of bezlab-train beside the env's own frames/s under the same collector.

    python experiments/bench/train_throughput.py [--num-envs 128] [--frames 200000] [--json out.json]
                                                 [--backend warp]

In one process, at the same number of robots N and the walk task as configured (conf/):
  (a) env only: a TorchRL `Collector` over the walk env, batches of N x algo.horizon frames, with
      a random policy (uniform actions) and with the untrained actor (the policy network's
      forward pass and sampling, no updates);
  (b) training: `bezlab.train.train` with the default algo config (collection, GAE, PPO epochs,
      checkpoints, CSV logs), for `--frames` frames, with the PPO update on all cores
      (`update_threads=0`, the default) and, as the baseline, on one (`update_threads=1`), in
      float32 and, where the CPU has native bf16, in bfloat16 (`algo.update_precision`);
  (c) the update's floor: the actor's and the critic's MLPs alone (plain torch, no TorchRL, no
      loss), forward and backward and an Adam step on random inputs, as many minibatches as one
      PPO update takes, on all cores: how much of an update is the networks' arithmetic.
Frames are robot control steps. The ratio training / env-with-actor is the share of the time
left to collection once PPO's updates are added; 1 - ratio is what the updates cost. The env with
the actor is measured before and after the trainings, and the ratio taken against the mean of
the two: on a shared machine whose speed drifts, one figure taken before would bias it.
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
import time
from pathlib import Path

import torch
from torchrl.collectors import Collector
from torchrl.envs.utils import RandomPolicy

from bezlab.envs.factory import compose_config, env_from_config
from bezlab.nn.models import make_actor_critic, mlp
from bezlab.objectives.ppo import autocast, update_dtype
from bezlab.train import torch_threads, train


def collector_frames_per_s(cfg, policy_kind: str, frames: int) -> float:
    """Frames/s of a sync Collector stepping the env with `policy_kind` (random | actor);
    the first batch (reset, warm-up) is not timed."""
    env = env_from_config(cfg)
    if policy_kind == "random":
        policy = RandomPolicy(env.action_spec)
    else:
        policy, _, _ = make_actor_critic(env.obs_dim, env.action_spec, cfg.algo)
    per_batch = cfg.num_envs * cfg.algo.horizon
    batches = max(2, -(-frames // per_batch))
    collector = Collector(env, policy, frames_per_batch=per_batch, total_frames=batches * per_batch,
                          auto_register_policy_transforms=False)
    timed, start = 0, None
    for batch in collector:
        if start is None:  # after the warm-up batch
            start = time.perf_counter()
            continue
        timed += batch.numel()
    elapsed = time.perf_counter() - start
    collector.shutdown()
    return timed / elapsed


def network_floor_s(cfg, obs_dim: int, act_dim: int, repeats: int = 5, dtype=None) -> float:
    """Seconds of one PPO update's arithmetic alone: epochs x minibatches of forward, backward
    and a fused Adam step of the actor's and the critic's MLPs on random inputs (best of `repeats`),
    under CPU autocast to `dtype` if given (as a bf16 update runs them)."""
    actor, critic = mlp(obs_dim, act_dim, cfg.algo), mlp(obs_dim, 1, cfg.algo)
    optim = torch.optim.Adam([*actor.parameters(), *critic.parameters()], fused=True)
    per_batch = cfg.num_envs * cfg.algo.horizon
    steps = cfg.algo.epochs * max(1, per_batch // cfg.algo.minibatch)
    x = torch.randn(min(cfg.algo.minibatch, per_batch), obs_dim)
    best = float("inf")
    with torch_threads(os.cpu_count() or 1):
        for _ in range(repeats + 1):  # the first is a warm-up
            start = time.perf_counter()
            for _ in range(steps):
                with autocast(dtype):
                    loss = actor(x).float().square().mean() + critic(x).float().square().mean()
                optim.zero_grad()
                loss.backward()
                optim.step()
            best = min(best, time.perf_counter() - start)
    return best


def train_frames_per_s(cfg, frames: int) -> dict:
    """bezlab.train.train for `frames` frames in a temporary run directory."""
    with tempfile.TemporaryDirectory(prefix="bezlab-bench-") as run_dir:
        start = time.perf_counter()
        metrics = train(cfg, Path(run_dir))
        wall = time.perf_counter() - start
    loop_s = metrics["minutes"] * 60  # the training loop alone, after env and model setup
    return {"frames": int(metrics["frames"]), "frames_per_s": metrics["frames"] / loop_s,
            "loop_s": loop_s, "wall_s": wall, "last_update_s": metrics["update_s"],
            "return": float(metrics["return"])}  # the last episode return: the same seed learns alike


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--num-envs", type=int, default=128, help="robots N (default 128)")
    parser.add_argument("--frames", type=int, default=196_608,
                        help="frames for training and for each env-only measurement (default 196608 = 48 "
                             "batches of 128 x 32)")
    parser.add_argument("--overrides", nargs="*", default=[],
                        help="extra Hydra overrides for both sides, e.g. algo=ppo_isaac")
    parser.add_argument("--backend", choices=("c", "warp"), default="c",
                        help="sim.backend: c (MuJoCo's C engine) or warp (MuJoCo Warp; GPU, else warp's CPU device)")
    parser.add_argument("--json", help="also write the figures to this file")
    args = parser.parse_args()
    torch.set_num_threads(1)  # as bezlab-train does: MuJoCo's batch threads use the cores

    cfg = compose_config("train", [f"num_envs={args.num_envs}", f"frames={args.frames}",
                                   "eval.episodes=0", "record.steps=0", f"sim.backend={args.backend}",
                                   *args.overrides])
    per_batch = cfg.num_envs * cfg.algo.horizon
    print(f"walk env ({cfg.sim.backend} backend), N={cfg.num_envs}, algo={cfg.algo.name} (hidden {list(cfg.algo.hidden)}, "
          f"horizon {cfg.algo.horizon}, {cfg.algo.epochs} epochs, minibatch {cfg.algo.minibatch}), "
          f"{per_batch} frames/batch, {args.frames} frames, torch threads {torch.get_num_threads()}")

    random_fps = collector_frames_per_s(cfg, "random", args.frames)
    print(f"(a) env only, random policy:   {random_fps:9.0f} frames/s")
    actor_fps_before = collector_frames_per_s(cfg, "actor", args.frames)
    print(f"(a) env only, untrained actor: {actor_fps_before:9.0f} frames/s")
    runs = {}
    # the baseline (float32 update on one core) first, then all cores, then all cores in bfloat16
    for label, threads, precision in (("1 thread", 1, "float32"), ("all cores", 0, "float32"),
                                      ("all cores, bf16", 0, "bfloat16")):
        if precision == "bfloat16" and update_dtype("auto", "cpu") is None:
            print(f"(b) training, update on {label}: skipped (this CPU has no native bf16)")
            continue
        cfg.update_threads, cfg.algo.update_precision = threads, precision
        runs[label] = trained = train_frames_per_s(cfg, args.frames)
        print(f"(b) training, update on {label}: {trained['frames_per_s']:7.0f} frames/s "
              f"({trained['frames']} frames in {trained['loop_s']:.1f} s; last update {trained['last_update_s']:.2f} s; "
              f"episode return then {trained['return']:.1f})")
    # this machine's speed drifts (shared VMs: up to 1.5x within minutes), so the env-only figure is
    # measured again after the trainings and the ratio taken against the mean of both
    actor_fps_after = collector_frames_per_s(cfg, "actor", args.frames)
    print(f"(a) env only, untrained actor, after the trainings: {actor_fps_after:9.0f} frames/s")
    actor_fps = (actor_fps_before + actor_fps_after) / 2
    for label, run in runs.items():
        print(f"ratio training / env with actor, update on {label}: {run['frames_per_s'] / actor_fps:.2f} "
              f"(against the env before / after alone: {run['frames_per_s'] / actor_fps_before:.2f} / "
              f"{run['frames_per_s'] / actor_fps_after:.2f}; training / random policy: {run['frames_per_s'] / random_fps:.2f}; "
              f"{run['frames_per_s'] / runs['1 thread']['frames_per_s']:.2f}x the one-thread float32 update)")
    trained = runs.get("all cores, bf16", runs["all cores"])
    ratio = trained["frames_per_s"] / actor_fps
    env = env_from_config(cfg)
    floors = {}
    for label, run in runs.items():
        floors[label] = floor = network_floor_s(cfg, env.obs_dim, env.action_spec.shape[-1],
                                                dtype=torch.bfloat16 if "bf16" in label else None)
        print(f"(c) update on {label}: one PPO update {run['last_update_s']:.3f} s; the networks' forward, backward "
              f"and Adam alone (all cores) {floor:.3f} s ({100 * floor / run['last_update_s']:.0f} %); collecting its "
              f"{per_batch} frames with the actor: {per_batch / actor_fps:.3f} s")

    if args.json:
        with open(args.json, "w") as f:
            json.dump({"num_envs": cfg.num_envs, "frames_per_batch": per_batch,
                       "algo": {k: cfg.algo[k] for k in ("name", "epochs", "minibatch", "horizon")}
                       | {"hidden": list(cfg.algo.hidden)},
                       "env_random_frames_per_s": random_fps, "env_actor_frames_per_s": actor_fps,
                       "env_actor_frames_per_s_before": actor_fps_before, "env_actor_frames_per_s_after": actor_fps_after,
                       "train": runs, "ratio_train_to_env_actor": ratio,
                       "update_networks_alone_s": floors,
                       "ratio_train_to_env_random": trained["frames_per_s"] / random_fps}, f, indent=2)


if __name__ == "__main__":
    main()
