"""The learning curve of the default recipe with the PPO update in float32 and in bfloat16:

    python experiments/bench/precision_curve.py [--frames 1000000] [--seeds 0 1] [--dir runs/precision]

Trains `bezlab-train` (conf/train.yaml, the main job's walk) once per precision and seed into
`<dir>/<precision>_s<seed>` (a run already there is read, not trained again), then prints the mean
episode return in four windows of frames, per run, and the float32 / bfloat16 gap beside the gap
between seeds: bf16 leaves learning unchanged where its gap is within the seeds'. Training
frames/s are the runs' own (train_throughput.py measures the ratio on an idle machine).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from bezlab.envs.factory import compose_config
from bezlab.report import read_scalar
from bezlab.train import train

PRECISIONS = ("float32", "bfloat16")


def windows(rows: list[tuple[float, float]], frames: int, n: int = 4) -> list[float]:
    """Mean return over each of `n` equal windows of frames."""
    out = []
    for k in range(n):
        lo, hi = k * frames / n, (k + 1) * frames / n
        vals = [r for f, r in rows if lo < f <= hi]
        out.append(sum(vals) / len(vals) if vals else float("nan"))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--frames", type=int, default=1_000_000)
    parser.add_argument("--seeds", type=int, nargs="*", default=[0, 1])
    parser.add_argument("--dir", default="runs/precision")
    parser.add_argument("--overrides", nargs="*", default=[], help="extra Hydra overrides, e.g. update_threads=1")
    args = parser.parse_args()
    curves = {}
    for precision in PRECISIONS:
        for seed in args.seeds:
            run = Path(args.dir) / f"{precision}_s{seed}"
            if not (run / "checkpoint.pt").exists():
                cfg = compose_config("train", [f"frames={args.frames}", f"seed={seed}", f"algo.update_precision={precision}",
                                               "eval.episodes=0", "record.steps=0", *args.overrides])
                run.mkdir(parents=True, exist_ok=True)
                train(cfg, run)
            curves[precision, seed] = windows(read_scalar(run, "episode/return"), args.frames)
    edges = [f"{(k + 1) * args.frames / 4 / 1e6:.2f}M" for k in range(4)]
    print(f"mean episode return in windows of frames ending at {', '.join(edges)}")
    for (precision, seed), w in curves.items():
        print(f"  {precision:8s} seed {seed}: " + "  ".join(f"{v:8.1f}" for v in w))
    for seed in args.seeds:
        gap = [b - a for a, b in zip(curves["float32", seed], curves["bfloat16", seed])]
        print(f"  bfloat16 - float32, seed {seed}: " + "  ".join(f"{v:8.1f}" for v in gap))
    if len(args.seeds) >= 2:
        a, b = args.seeds[:2]
        for precision in PRECISIONS:
            gap = [y - x for x, y in zip(curves[precision, a], curves[precision, b])]
            print(f"  seed {b} - seed {a}, {precision}: " + "  ".join(f"{v:8.1f}" for v in gap))


if __name__ == "__main__":
    main()
