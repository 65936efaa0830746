"""Events at reset and at intervals: a reference-state start puts reset robots in a clip's
frames, a push arrives on its interval and not before, and bad event config names its field."""

from __future__ import annotations

import numpy as np
import pytest
import torch

import bezlab
from bezlab.motion.clip import load_clip
from bezlab.robot import constants as C


def test_reference_state_starts_robots_in_frames_of_the_clip():
    env = bezlab.make_env("walk", 6, overrides=["+task.events.reference_state={mode: reset, clips: [walk]}"], seed=3)
    env.reset()
    joints = env.sim.qpos[:, env.sim.joint_qpos]
    clip = load_clip("walk").joint_pos.clip(env.sim.lower, env.sim.upper)
    nearest = np.abs(joints[:, None, :] - clip[None]).max(-1).min(-1)  # [robots]: distance to its frame
    assert nearest.max() < 1e-6
    ready = np.array(C.ready_pose_vector())
    assert np.abs(joints - ready).max() > 0.05  # not the ready pose: a walking frame
    out = env.rollout(20, break_when_any_done=False)
    assert torch.isfinite(out["next", "observation"]).all() and not out["next", "unstable"].any()


def test_share_zero_keeps_the_ready_pose():
    env = bezlab.make_env("walk", 4, overrides=["+task.events.reference_state={mode: reset, clips: [walk], "
                                                "share: 0.0}"])
    env.reset()
    assert np.abs(env.sim.qpos[:, env.sim.joint_qpos] - np.array(C.ready_pose_vector())).max() < 0.1


def test_a_push_arrives_on_its_interval():
    dt = 1 / 120
    env = bezlab.make_env("walk", 3, overrides=["+task.events.push={mode: interval, interval_s: [0.05, 0.05], "
                                                "speed: 1.0}"])
    env.reset()
    td = env.reset().set("action", torch.zeros(3, 18))
    speeds = []
    for _ in range(8):
        env.step(td)
        speeds.append(float(np.abs(env.sim.qvel[:, env.sim.root_dof:env.sim.root_dof + 2]).max()))
    push_step = round(0.05 / dt) - 1  # the 6th control step (index 5)
    assert max(speeds[:push_step]) < 0.2 and speeds[push_step] > 0.8


@pytest.mark.parametrize("event, message", [
    ("{mode: sometimes}", "mode must be one of"),
    ("{mode: interval}", "interval_s must be"),
    ("{mode: interval, interval_s: [1, 2], force: 3}", "unknown parameters \\['force'\\]"),
])
def test_bad_event_config_names_its_field(event, message):
    with pytest.raises(ValueError, match=message):
        bezlab.make_env("walk", 2, overrides=[f"+task.events.push={event}"])


def test_next_goal_redraws_only_the_goals_reached():
    env = bezlab.make_env("walk", 4, seed=1, overrides=[
        "task.params.goal_mode=random", "task.terminations.goal_reached=null",
        "+task.events.next_goal={mode: step, distance: 0.1}"])
    td = env.reset().set("action", torch.zeros(4, 18))
    torso = env.state.torso_pos[:, :2].clone()
    env.task.goal_xy[0] = torso[0]                   # robot 0 stands on its goal
    before = env.task.goal_xy.clone()
    out = env.step(td)
    after = env.task.goal_xy
    assert torch.equal(after[1:], before[1:])        # the others keep theirs
    assert (after[0] - torso[0]).norm() >= 0.3 - 1e-6  # a new one, min_distance away
    assert not out["next", "done"].any()             # and reaching a goal ended nothing


def test_next_goal_refuses_a_task_without_goals_to_draw():
    with pytest.raises(ValueError, match="next_goal needs a task that draws goals"):
        bezlab.make_env("kick", 2, overrides=["+task.events.next_goal={mode: step}"])
