"""Pretrained skills that install with bezlab: `bezlab-eval policy=walk`, `bezlab-play
policy=kick`, `bezlab-export policy=walk` run them on a fresh install, with no training.

Each `<name>.pt` holds a trained actor with its observation normaliser, the config that made it,
and where it came from: `python -m bezlab.policies <run dir> <name>` writes one from a training
run's checkpoint. Policies shipped since 2026-12-21 also keep their critic, its layers in half
precision (no optimiser state; under 1 MB in all), so `init_from=policy:<name>` fine-tunes under
the critic that trained it instead of a fresh one. They load like checkpoints, with
`torch.load(weights_only=True)`.
"""

from __future__ import annotations

import argparse
from importlib import resources
from pathlib import Path

# what a shipped policy keeps of a training checkpoint
KEPT = ("actor", "config", "overrides", "obs_dim", "frames", "iteration", "minutes", "curriculum")


def folder() -> Path:
    return Path(str(resources.files("bezlab.policies")))


def available() -> list[str]:
    """Names of the shipped policies, e.g. ["kick", "walk", "walk_thesis_pd"]."""
    return sorted(p.stem for p in folder().glob("*.pt"))


def path(name: str) -> Path:
    """The file of a shipped policy, by name; a clear error naming the ones there are."""
    if name not in available():
        raise ValueError(f"unknown policy {name!r}; shipped policies: {available()}")
    return folder() / f"{name}.pt"


def ship(run: str | Path, name: str, out_dir: str | Path | None = None) -> Path:
    """Write a training run's final policy as `<out_dir or the package>/<name>.pt`."""
    from bezlab.curricula.curriculum import checked_name
    from bezlab.training import checkpoint

    name = checked_name(name, "name")
    ckpt = finished(run)
    policy = {k: ckpt[k] for k in KEPT if k in ckpt}
    if "critic" in ckpt:  # a critic to fine-tune under
        policy["critic"] = half_layers(ckpt["critic"])
    policy["final"] = True
    policy["source"] = str(checkpoint.resolve(run))
    return checkpoint.save_atomic(policy, Path(out_dir or folder()) / f"{name}.pt")


def attach_critic(run: str | Path, name: str, out_dir: str | Path | None = None,
                  policy_file: str | Path | None = None) -> Path:
    """Give the shipped policy `name` the critic of `run`, a run that fitted one to it with its
    actor frozen (`init_from=policy:<name> algo.critic_warmup=<more updates than the run has>`):
    the actor, its normaliser, config and provenance stay as shipped, so every result measured
    of the policy still holds; a fine-tune from it then starts under a critic that knows it.
    `policy_file`: the policy to read instead of the shipped `name`."""
    import torch

    from bezlab.training import checkpoint

    shipped, fit = checkpoint.load(policy_file or path(name)), finished(run)
    same = shipped["actor"].keys() == fit["actor"].keys() and all(
        torch.equal(shipped["actor"][k], fit["actor"][k]) for k in shipped["actor"])
    if not same:
        raise ValueError(f"{run} changed policy {name!r}'s actor: fit its critic with init_from=policy:{name} and "
                         "algo.critic_warmup larger than the run's updates")
    policy = {**shipped, "critic": half_layers(fit["critic"]),
              "critic_source": str(checkpoint.resolve(run)), "critic_frames": fit["frames"]}
    return checkpoint.save_atomic(policy, Path(out_dir or folder()) / f"{name}.pt")


def finished(run: str | Path) -> dict:
    """The checkpoint of a finished run; an error for one still running or stopped early."""
    from bezlab.training import checkpoint

    ckpt = checkpoint.load(run)
    if not ckpt.get("final", False):
        raise ValueError(f"{run} is not a finished run (its checkpoint is not final)")
    return ckpt


def half_layers(state: dict) -> dict:
    """A network's layer weights and biases in float16 (half the bytes); anything else (the
    normaliser's statistics) as it is."""
    return {k: v.half() if k.endswith((".weight", ".bias")) and v.is_floating_point() else v
            for k, v in state.items()}


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="python -m bezlab.policies", description=ship.__doc__)
    parser.add_argument("run", help="a finished run dir or checkpoint.pt")
    parser.add_argument("name", help="the policy's name, e.g. walk")
    parser.add_argument("--out-dir", default=None, help="where to write (default: the package)")
    parser.add_argument("--critic-only", action="store_true",
                        help="keep the shipped <name> as it is and add the run's critic (see attach_critic)")
    args = parser.parse_args(argv)
    out = (attach_critic if args.critic_only else ship)(args.run, args.name, args.out_dir)
    print(f"wrote {out} ({out.stat().st_size / 1024:.0f} KiB)")
