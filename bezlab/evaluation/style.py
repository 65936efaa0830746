"""Style scores that no policy trained against: how much like the reference motion each policy moves.

The discriminator a policy trained with is a biased judge of it: it was fitted to reject that
very policy's recent transitions, so its style reward falls while the policy improves (AMP's
early phase). `judge_style` trains a fresh discriminator on the reference clips against the
transitions of several policies at once, in equal numbers, and returns each policy's mean style
reward under it. A policy whose motion is closer to the reference scores higher.

    pairs = {"start": policy_transitions(env, untrained, 64), "end": policy_transitions(env, trained, 64)}
    scores = judge_style(["jump"], pairs, dt=env.control_dt)           # {"start": 0.1, "end": 0.4}

`pose_error(pairs, clips)` is the interpretable side: the nearest clip frame's RMS joint-angle and
foot-position difference, averaged over the policy's states.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import torch
from torchrl.envs.utils import ExplorationType, set_exploration_type

from bezlab.motion.sampler import TransitionSampler
from bezlab.objectives.amp import AMPDiscriminatorLoss, discriminator_step, make_discriminator, transition_pairs


@torch.no_grad()
def policy_transitions(env, actor, steps: int, deterministic: bool = False) -> torch.Tensor:
    """(amp_obs, next amp_obs) pairs [num_envs * steps, 2 * D] of `actor` acting in `env` (which
    must serve ("amp_obs")), sampled as in training (the policy's exploration noise included), or
    `deterministic`: its mean action, the motion it has learnt."""
    with set_exploration_type(ExplorationType.DETERMINISTIC if deterministic else ExplorationType.RANDOM):
        return transition_pairs(env.rollout(steps, actor, break_when_any_done=False))


def judge_style(clips: Sequence, policies: Mapping[str, torch.Tensor], dt: float, steps: int = 400,
                batch: int = 512, hidden: Sequence[int] = (128, 128), lr: float = 3e-4,
                gradient_penalty_coef: float = 5.0, seed: int = 0, robot: Mapping | None = None) -> dict[str, float]:
    """Mean style reward max(0, 1 - 0.25 (D - 1)^2) of each policy's transitions under a fresh
    least-squares discriminator trained for `steps` on `clips` against all `policies` equally.
    The clips must pass the validator for `robot` (the run's robot config; None: the default
    servos): a NaN or implausible clip is a ValueError naming its field and frame."""
    if len(policies) < 1 or any(len(p) == 0 for p in policies.values()):
        raise ValueError(f"judge_style needs at least one policy with transitions, got "
                         f"{ {k: len(v) for k, v in policies.items()} }")
    gen = torch.Generator().manual_seed(seed)
    torch.manual_seed(seed)  # the discriminator's initial weights
    sampler = TransitionSampler(list(clips), dt=dt, k=2, seed=seed, robot=robot)
    loss = AMPDiscriminatorLoss(make_discriminator(sampler.observation_dim, tuple(hidden)),
                                gradient_penalty_coef=gradient_penalty_coef)
    optim = torch.optim.Adam(loss.parameters(), lr=lr)
    names = list(policies)
    share = max(1, batch // len(names))
    for _ in range(steps):
        drawn = [policies[k][torch.randint(len(policies[k]), (share,), generator=gen)] for k in names]
        discriminator_step(loss, optim, sampler.sample(share * len(names)), torch.cat(drawn))
    loss.eval()
    return {k: float(loss.style_reward(policies[k]).mean()) for k in names}


JOINTS = slice(13, 31)  # joint positions in an AMP observation (bezlab.motion.features)
FEET = slice(49, 55)    # left and right foot relative to the root, heading frame


def pose_error(policy_pairs: torch.Tensor, clips: Sequence, robot: Mapping | None = None) -> dict[str, float]:
    """An interpretable distance of a policy's motion to the clips: for each of its states, the
    nearest clip frame's RMS joint-angle difference (rad) and foot-position difference (m),
    averaged over the states. 0 for a policy that only ever takes poses of the clip. The clips
    are validated for `robot` first, as `judge_style` does."""
    return nearest_pose_error(first_states(policy_pairs), reference_observations(clips, robot))


def first_states(policy_pairs: torch.Tensor) -> torch.Tensor:
    """The first state of each (s, s') pair [n, D], in float64."""
    return policy_pairs[:, :policy_pairs.shape[-1] // 2].double()


def reference_observations(clips: Sequence, robot: Mapping | None = None) -> torch.Tensor:
    """The clips' AMP observations [frames, D] in float64, each clip validated for `robot` first."""
    return torch.cat([c.amp_observations() for c in TransitionSampler(list(clips), robot=robot).clips]).double()


def nearest_pose_error(states: torch.Tensor, ref: torch.Tensor) -> dict[str, float]:
    """`pose_error` of policy states [n, D] against reference observations [frames, D]."""
    d_joint = torch.cdist(states[:, JOINTS], ref[:, JOINTS])  # [n, frames]
    nearest = d_joint.argmin(dim=1)
    joint_rms = d_joint.gather(1, nearest[:, None])[:, 0] / (JOINTS.stop - JOINTS.start) ** 0.5
    feet = (states[:, FEET] - ref[nearest][:, FEET]).reshape(-1, 2, 3).norm(dim=-1).mean(-1)
    return {"joint_rms_rad": float(joint_rms.mean()), "feet_m": float(feet.mean())}


def reference_clips(checkpoint: str, clips: Sequence | None = None) -> list:
    """The clips to judge a run against: `clips`, else the run's AMP clips (a clear error if neither)."""
    from bezlab.training import checkpoint as ckpt

    if clips:
        return list(clips)
    amp = ckpt.load(checkpoint)["config"]["algo"].get("amp")
    chosen = list(amp["clips"] if amp else [])
    if not chosen:
        raise ValueError("this run trained without AMP: name the reference clips to judge it against, "
                         "e.g. bezlab-eval ... style=true clips=[walk]")
    return chosen


def judge_checkpoint(checkpoint: str, clips: Sequence | None = None, robots: int = 32, steps: int = 120,
                     seed: int = 0) -> dict[str, float]:
    """`judge_style` of a run's policy against an untrained one of the same architecture, on the
    run's AMP clips (or `clips`): {"trained": ..., "untrained": ...}. `bezlab-eval ... style=true`."""
    from bezlab.evaluation.policy import load_policy
    from bezlab.nn.models import make_actor_critic

    clips = reference_clips(checkpoint, clips)
    env, actor, cfg = load_policy(checkpoint, robots, ["+task.amp_observation=true"], seed)
    torch.manual_seed(seed)
    untrained, _, _ = make_actor_critic(env.obs_dim, env.action_spec, cfg.algo)
    pairs = {"trained": policy_transitions(env, actor, steps), "untrained": policy_transitions(env, untrained, steps)}
    # the clips are judged for the robot profile the run trained in
    scores = judge_style(clips, pairs, dt=env.control_dt, seed=seed, robot=cfg.robot)
    for name, p in pairs.items():  # beside the judge's score, how far each moves from the clips' poses
        scores |= {f"{name}_{k}": v for k, v in pose_error(p, clips, robot=cfg.robot).items()}
    return scores
