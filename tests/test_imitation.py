"""Interpretable imitation measures on hand-built inputs."""

import torch

from bezlab.evaluation.imitation import clip_coverage_error, imitation_scores, wasserstein_1d
from bezlab.motion.clip import load_clip


def clip_pairs(name):
    obs = load_clip(name).amp_observations()
    return torch.cat([obs[:-1], obs[1:]], -1)


def test_wasserstein_of_a_shift_is_the_shift():
    a = torch.randn(2000, 3, generator=torch.Generator().manual_seed(0))
    assert torch.allclose(wasserstein_1d(a, a + 0.25), torch.full((3,), 0.25, dtype=torch.float64), atol=1e-6)
    assert wasserstein_1d(a, a).abs().max() < 1e-9


def test_the_clip_itself_is_close_and_standing_still_in_its_first_pose_is_not():
    exact = imitation_scores(clip_pairs("walk"), ["walk"])
    assert exact["joint_w1_rad"] < 0.01 and exact["coverage_rad"] < 1e-6 and exact["joint_rms_rad"] < 1e-6
    still = clip_pairs("walk")[:1].repeat(200, 1)  # the clip's first pose, held
    scores = imitation_scores(still, ["walk"])
    assert scores["joint_rms_rad"] < 1e-6            # every state is a clip pose: pose_error cannot tell
    assert scores["joint_w1_rad"] > 0.02 and clip_coverage_error(still, ["walk"]) > 0.05  # these can
