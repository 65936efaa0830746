"""A NaN or implausible clip never reaches training or the judge: AMP training (bezlab-train
algo=amp, through the reference-window sampler it builds), the style judge and load_clip(check=True)
refuse it before anything is simulated, naming the field, the frame and the joint; and the profile
a clip is judged for is the robot config in use."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from bezlab.motion.clip import MotionClip, load_clip
from bezlab.robot import constants as C

NAN_FRAME, NAN_JOINT = 7, "left_leg_motor_2"
NAN_MESSAGE = rf"joint_pos is not finite \(nan\) at frame {NAN_FRAME} \(t=[\d.]+ s\), joint {NAN_JOINT}"


@pytest.fixture(scope="module")
def nan_clip(tmp_path_factory):
    """The built-in walk with one NaN joint angle, saved as a clip file."""
    walk = load_clip("walk")
    q = walk.joint_pos.copy()
    q[NAN_FRAME, C.joint_index(NAN_JOINT)] = np.nan
    clip = MotionClip(walk.fps, walk.root_pos, walk.root_quat, q, name="walk_nan")
    return clip.save(tmp_path_factory.mktemp("clips") / "walk_nan.npz")


def test_load_clip_with_check_refuses_a_nan_naming_field_frame_and_joint(nan_clip):
    load_clip(nan_clip)  # without the check it loads (the validator is what refuses it)
    with pytest.raises(ValueError, match=NAN_MESSAGE):
        load_clip(nan_clip, check=True)


def test_amp_training_refuses_a_nan_clip_before_simulating(nan_clip, tmp_path, monkeypatch):
    """bezlab-train algo=amp with the NaN clip: ValueError naming field, frame and joint, raised
    while the trainer is set up (no batch collected, no checkpoint written, so no "final" policy)."""
    import bezlab.train as trainer
    from bezlab.envs.factory import compose_config
    from bezlab.train import train

    def no_collecting(*args, **kwargs):
        raise AssertionError("a batch was collected with a NaN reference clip")

    monkeypatch.setattr(trainer, "make_collector", no_collecting)
    cfg = compose_config("train", ["task=jump", "algo=amp", "num_envs=4", "algo.horizon=8", "algo.minibatch=32",
                                   "algo.hidden=[16,16]", "algo.amp.hidden=[16,16]", "eval.episodes=0",
                                   "record.steps=0", "frames=64", f"algo.amp.clips=[{nan_clip}]"])
    with pytest.raises(ValueError, match=NAN_MESSAGE):
        train(cfg, tmp_path / "run")
    assert not list((tmp_path / "run").glob("*.pt"))


def test_the_style_judge_refuses_a_nan_clip(nan_clip):
    from bezlab.evaluation.style import judge_style, pose_error
    from bezlab.motion.features import AMP_OBS_DIM

    pairs = {"policy": torch.zeros(8, 2 * AMP_OBS_DIM)}
    with pytest.raises(ValueError, match=NAN_MESSAGE):
        judge_style([str(nan_clip)], pairs, dt=0.02, steps=1)
    with pytest.raises(ValueError, match=NAN_MESSAGE):
        pose_error(pairs["policy"], [str(nan_clip)])


def test_the_sampler_judges_clips_for_the_profile_it_is_given():
    """The walk played 1.5x fast: within the thesis's PD drive (no torque-speed line), over the
    MX-28's no-load speed; the sampler AMP and the judge use says which profile refused it."""
    from bezlab.envs.factory import compose_config
    from bezlab.motion.sampler import TransitionSampler

    walk = load_clip("walk")
    fast = MotionClip(walk.fps * 1.5, walk.root_pos, walk.root_quat, walk.joint_pos, name="walk_x1.5")
    TransitionSampler([fast], robot=compose_config("env", ["robot=thesis_pd"]).robot)
    with pytest.raises(ValueError, match=r"(?s)not plausible for Bez with robot=bez \(ax12/mx28 servos\).*servo_speed"):
        TransitionSampler([fast], robot=compose_config("env", ["robot=bez"]).robot, profile="bez")
