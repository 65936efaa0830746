"""Scripted keyframe motions: the CSV format, the shipped kick, the player, a scripted kick."""

import pytest
import torch

import bezlab
from bezlab.cli import EVAL_KEYS, parse, run_scripted_eval, scripted_overrides
from bezlab.motion import KeyframeMotion, KeyframePlayer, available_motions, load_motion, read_motion, write_motion
from bezlab.robot import constants as C

READY = torch.tensor(C.ready_pose_vector())
J = C.joint_index


def test_shipped_rightkick_has_the_team_figures():
    assert "rightkick" in available_motions()
    m = load_motion("rightkick")
    assert m.times == (0.5, 1.5, 2, 2.5, 5, 8, 8.1, 8.3)
    assert len(m.joints) == 16 and "head_motor_0" not in m.joints
    assert m.labels[0] == "stance" and m.labels[6] == "kick"
    pose = m.pose()
    assert pose[6, J("right_leg_motor_2")] == 1.5 and pose[4, J("right_leg_motor_3")] == -1.0
    assert pose[0, J("head_motor_1")] == 0.0  # not in the file: the ready pose
    assert m.required_action_scale() == pytest.approx(1.0)  # the arms swing to +-1


def test_csv_round_trip(tmp_path):
    m = load_motion("rightkick")
    assert KeyframeMotion.from_csv(m.to_csv(), name="rightkick") == m
    write_motion(m, tmp_path / "kick2.csv")
    back = read_motion(tmp_path / "kick2.csv")
    assert back.times == m.times and back.joints == m.joints and back.targets == m.targets
    assert back.name == "kick2"
    odd = KeyframeMotion("odd", (0.0, 1 / 3), ("right_leg_motor_2",), ((0.1,), (3.141592653589793 / 7,)))
    assert KeyframeMotion.from_csv(odd.to_csv(), name="odd") == odd  # no digits lost


@pytest.mark.parametrize("text, match", [
    ("time,0,1\nleft_leg_motor_9,0,0\nright_knee,1,1\n", r"unknown joints \['left_leg_motor_9', 'right_knee'\]"),
    ("time,0,1\nleft_leg_motor_1,0\n", "has 1 values for 2 keyframes"),
    ("time,1,0.5\nleft_leg_motor_1,0,0\n", "strictly increasing"),
    ("time,0,1\nleft_leg_motor_1,0,x\n", "not a number"),
    ("t,0,1\nleft_leg_motor_1,0,0\n", "first row must be"),
    ("time,0,1\nleft_leg_motor_1,0,0\nleft_leg_motor_1,1,1\n", "more than once"),
])
def test_bad_files_are_clear_errors(text, match):
    with pytest.raises(ValueError, match=match):
        KeyframeMotion.from_csv(text, name="bad")


def test_unknown_motion_names_the_available_ones():
    with pytest.raises(ValueError, match=r"unknown motion 'leftkick'; available: \[.*'rightkick'"):
        load_motion("leftkick")


def test_player_targets_interpolate_the_keyframes():
    env = bezlab.make_env("kick", 1)
    m = load_motion("rightkick")
    p = KeyframePlayer(m, env)
    pose = torch.tensor(m.pose(), dtype=torch.float32)
    times = torch.tensor(m.times, dtype=torch.float64)
    assert torch.allclose(p.targets(times), pose, atol=1e-6)
    mid = (times[:-1] + times[1:]) / 2
    assert torch.allclose(p.targets(mid), (pose[:-1] + pose[1:]) / 2, atol=1e-6)
    assert torch.allclose(p.targets(torch.tensor([0.0, 0.25])), torch.stack([READY, (READY + pose[0]) / 2]), atol=1e-6)
    assert torch.allclose(p.targets(torch.tensor([20.0])), pose[-1:], atol=1e-6)  # held after the end
    held = KeyframePlayer(m, env, from_ready=False)
    assert torch.allclose(held.targets(torch.tensor([0.0])), pose[:1], atol=1e-6)
    acts = p.actions(times)
    assert torch.allclose(acts, ((pose - READY) / env.action_scale).clamp(-1, 1), atol=1e-6)


def test_player_acts_on_each_robots_own_clock():
    env = bezlab.make_env("kick", 2, seed=0)
    p = KeyframePlayer(load_motion("rightkick"), env)
    td = env.reset()
    for _ in range(30):
        td = env.step_mdp(env.step(p(td)))
    env.episode_step[1] = 0  # as if robot 1 had just been reset
    expect = p.actions(torch.tensor([31 / 120, 1 / 120]))
    assert torch.allclose(p(td)["action"], expect)
    # the env turns the action back into the target, then clips it to the joint limits
    target = env.ready_pose + env.action_scale * expect
    assert torch.allclose(target, p.targets(torch.tensor([31 / 120, 1 / 120])), atol=1e-5)


def test_player_refuses_an_action_scale_that_clips_the_motion():
    env = bezlab.make_env("kick", 1, ["task.action_scale=0.5"])
    with pytest.raises(ValueError, match="raise task.action_scale to at least 1.000"):
        KeyframePlayer(load_motion("rightkick"), env)
    p = KeyframePlayer(load_motion("rightkick"), env, clip=True)
    assert p.actions(torch.tensor([8.1])).abs().max() == 1.0
    with pytest.raises(RuntimeError, match="not bound"):
        KeyframePlayer(load_motion("rightkick"))(env.reset())


def test_scripted_rightkick_moves_the_ball_toward_the_goal():
    task, r = run_scripted_eval("rightkick", "kick", episodes=2, seed=0)
    assert task == "kick"
    assert r["ball_travel_m"] > 0.3 and r["kick_velocity_m_s"] > 0.2  # the ball went somewhere
    assert r["ball_angle_error_deg"] < 20  # ... forward, toward the goal
    assert set(r) >= {"kick_velocity_m_s", "accuracy_of_2", "pitch_deg", "fell_of_2"}


def test_eval_cli_scripted_options():
    opts, over = parse(["scripted=rightkick", "task=kick", "episodes=3", "task.params.ball_noise=0.01"],
                       EVAL_KEYS, "bezlab-eval")
    assert (opts["scripted"], opts["task"], opts["episodes"], over) == ("rightkick", "kick", 3,
                                                                        ["task.params.ball_noise=0.01"])
    with pytest.raises(SystemExit, match="also needs task="):
        parse(["scripted=rightkick"], EVAL_KEYS, "bezlab-eval")
    with pytest.raises(SystemExit, match="not both"):
        parse(["scripted=rightkick", "task=kick", "checkpoint=x.pt"], EVAL_KEYS, "bezlab-eval")
    with pytest.raises(SystemExit, match="or scripted="):
        parse(["episodes=3"], EVAL_KEYS, "bezlab-eval")
    # the motion's own ball placement, then the user's overrides, then the action scale it needs
    over = scripted_overrides("rightkick", "kick", ["task.action_scale=0.5"])
    assert over[0].startswith("task.params.ball_distance") and over[-1] == "task.action_scale=1"
    assert scripted_overrides("rightkick", "kick")[-1] == "task.params.ball_lateral=-0.03"
