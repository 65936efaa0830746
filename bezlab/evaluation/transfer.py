"""Held-out physics: named profiles (conf/physics/) the policy never trained on, and the gap
of each metric between training physics and a profile."""

from __future__ import annotations

from omegaconf import OmegaConf

from bezlab.envs.factory import available, config_dir


def held_out_profiles() -> list[str]:
    """The held-out physics profiles of conf/physics/ (none, the training physics, left out)."""
    return [p for p in available("physics") if p != "none"]


def physics_overrides(profile: str) -> list[str]:
    """The dotted overrides of a physics profile, e.g. ['sim.floor_friction=0.5']."""
    if profile not in available("physics") or profile == "none":
        raise ValueError(f"unknown physics profile {profile!r}; available: {held_out_profiles()}")
    cfg = OmegaConf.to_container(OmegaConf.load(config_dir() / "physics" / f"{profile}.yaml"))

    def flat(node, prefix=""):
        for key, value in node.items():
            if isinstance(value, dict):
                yield from flat(value, f"{prefix}{key}.")
            else:
                yield f"{prefix}{key}={value}".replace("'", "").replace(" ", "")
    return list(flat(cfg))


def gap_table(train: dict, held_out: dict, profile: str) -> str:
    """Markdown: each metric in training physics, in the profile, and the difference."""
    lines = [f"| metric | training physics | {profile} | gap |", "|---|---|---|---|"]
    for key, value in train.items():
        other = held_out.get(key)
        gap = other - value if isinstance(value, (int, float)) and isinstance(other, (int, float)) else ""
        fmt = (lambda x: f"{x:.3f}" if isinstance(x, float) else str(x))  # noqa: E731
        lines.append(f"| {key} | {fmt(value)} | {fmt(other)} | {fmt(gap)} |")
    return "\n".join(lines)
