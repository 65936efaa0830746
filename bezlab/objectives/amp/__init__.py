"""Adversarial Motion Priors: the discriminator loss and style reward (`loss.py`), and AMP as an
extension of `bezlab.objectives.ppo.PPO` (`extension.py`: `AMPStyle`, used by `bezlab-train
algo=amp`). The reference clips and their features are `bezlab.motion`."""

from bezlab.objectives.amp.extension import AMPStyle, discriminator_step
from bezlab.objectives.amp.loss import (
    ACTIVATIONS,
    AMPDiscriminator,
    AMPDiscriminatorLoss,
    combine_rewards,
    make_discriminator,
    make_policy_replay_buffer,
    transition_pairs,
)

__all__ = [
    "ACTIVATIONS", "AMPDiscriminator", "AMPDiscriminatorLoss", "AMPStyle", "combine_rewards",
    "discriminator_step", "make_discriminator", "make_policy_replay_buffer", "transition_pairs",
]
