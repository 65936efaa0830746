"""How closely a policy's motion covers a reference clip, in units one can read (rad, m).

`style.pose_error` asks, for each of the policy's states, how far the nearest clip frame is: a
policy that stands in the clip's first pose scores well on it. These measures look from the
other side too:

- `joint_distribution_distance`: per joint, the 1-D Wasserstein distance (rad) between the
  angles the policy visits and the angles the clip visits, averaged over the joints; the same for
  the feet's heights above the root (m). 0 when the policy spends its time in the clip's poses
  in the clip's proportions; a robot standing still scores the clip's spread.
- `clip_coverage_error`: for each clip frame, the nearest policy state's RMS joint-angle
  difference, averaged over the clip: how much of the clip the policy ever performs.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import torch

from bezlab.evaluation.style import (FEET, JOINTS, first_states, nearest_pose_error, policy_transitions,
                                     reference_observations)

QUANTILES = torch.linspace(0.0, 1.0, 101, dtype=torch.float64)
FEET_Z = slice(FEET.start + 2, FEET.stop, 3)  # the z of each foot relative to the root


def wasserstein_1d(a: torch.Tensor, b: torch.Tensor) -> torch.Tensor:
    """W1 distance between the empirical distributions of the columns of a [n, k] and b [m, k]
    (the mean gap between their quantiles), [k]."""
    qa = torch.quantile(a.double(), QUANTILES, dim=0)
    qb = torch.quantile(b.double(), QUANTILES, dim=0)
    return (qa - qb).abs().mean(0)


def _distribution_distance(states: torch.Tensor, ref: torch.Tensor) -> dict[str, float]:
    return {"joint_w1_rad": float(wasserstein_1d(states[:, JOINTS], ref[:, JOINTS]).mean()),
            "feet_height_w1_m": float(wasserstein_1d(states[:, FEET_Z], ref[:, FEET_Z]).mean())}


def _coverage(states: torch.Tensor, ref: torch.Tensor) -> float:
    d = torch.cdist(ref[:, JOINTS], states[:, JOINTS])  # [frames, n]
    return float(d.min(dim=1).values.mean() / (JOINTS.stop - JOINTS.start) ** 0.5)


def joint_distribution_distance(policy_pairs: torch.Tensor, clips: Sequence,
                                robot: Mapping | None = None) -> dict[str, float]:
    """Mean per-joint W1 (rad) and per-foot height W1 (m) between the policy's states and the clips'."""
    return _distribution_distance(first_states(policy_pairs), reference_observations(clips, robot))


def clip_coverage_error(policy_pairs: torch.Tensor, clips: Sequence, robot: Mapping | None = None) -> float:
    """Mean over clip frames of the nearest policy state's RMS joint-angle difference (rad)."""
    return _coverage(first_states(policy_pairs), reference_observations(clips, robot))


def imitation_scores(policy_pairs: torch.Tensor, clips: Sequence, robot: Mapping | None = None) -> dict[str, float]:
    """All the interpretable distances of a policy's transitions to the clips (validated once, for
    `robot`, the run's robot config; None: the default servos), lower is closer."""
    states, ref = first_states(policy_pairs), reference_observations(clips, robot)
    return {**nearest_pose_error(states, ref), **_distribution_distance(states, ref), "coverage_rad": _coverage(states, ref)}


def imitation_of_checkpoint(checkpoint: str, clips: Sequence, robots: int = 16, steps: int = 120,
                            seed: int = 0) -> dict[str, float]:
    """`imitation_scores` of a run's deterministic motion (`robots` x `steps` control steps)."""
    from bezlab.evaluation.policy import load_policy

    env, actor, cfg = load_policy(checkpoint, robots, ["+task.amp_observation=true"], seed)
    return imitation_scores(policy_transitions(env, actor, steps, deterministic=True), clips, robot=cfg.robot)
