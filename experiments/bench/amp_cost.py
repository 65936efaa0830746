"""The cost of AMP's discriminator side relative to PPO's update, measured in one run.

    python experiments/bench/amp_cost.py [--num-envs 128] [--frames 98304]

Trains the jump task twice with the same robots and frames: `algo=ppo` (the jump has no task
reward, so PPO learns nothing, but its update costs the same) and `algo=amp` (style reward,
replay buffer, a discriminator step per PPO minibatch). Prints the mean update time per batch
(`update_s`: everything after collection) and the training frames/s of each, and their ratios.
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import torch

from bezlab.envs.factory import compose_config
from bezlab.report import read_scalar
from bezlab.train import train


def mean_scalar(run_dir: Path, name: str, skip: int = 2) -> float:
    """Mean of a logged scalar, leaving out the first `skip` iterations (warm-up)."""
    values = [value for _, value in read_scalar(run_dir, name)][skip:]
    return sum(values) / len(values)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--num-envs", type=int, default=128)
    parser.add_argument("--frames", type=int, default=98304)
    args = parser.parse_args()
    torch.set_num_threads(1)
    results = {}
    for algo in ("ppo", "amp"):
        cfg = compose_config("train", [f"algo={algo}", "task=jump", f"num_envs={args.num_envs}",
                                       f"frames={args.frames}", "eval.episodes=0", "record.steps=0"])
        with tempfile.TemporaryDirectory() as tmp:
            train(cfg, Path(tmp))
            results[algo] = (mean_scalar(Path(tmp), "update_s"), mean_scalar(Path(tmp), "fps"))
        print(f"{algo}: update {results[algo][0]:.3f} s per batch of {args.num_envs * cfg.algo.horizon} "
              f"frames, training {results[algo][1]:.0f} frames/s")
    (ppo_u, ppo_f), (amp_u, amp_f) = results["ppo"], results["amp"]
    print(f"AMP update / PPO update: {amp_u / ppo_u:.2f}; AMP training / PPO training frames/s: {amp_f / ppo_f:.2f}")


if __name__ == "__main__":
    main()
