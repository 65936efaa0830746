"""Kick task: terms on hand-built states, ball-angle bounds on known angles, the env's reset."""

import math

import pytest
import torch
from torchrl.envs.utils import check_env_specs

import bezlab
from bezlab.envs.factory import env_config
from bezlab.envs.terms import REWARDS, TERMINATIONS
from bezlab.envs.terms.kick import BOUNDS, bearing_change, direction_error
from bezlab.robot import constants as C
from helpers import standing_state, zero_step


def kick_state(n=2, **kw):
    """Bez standing at the origin, ball 0.175 m ahead at rest, goal at (1, 0)."""
    return standing_state(n, ball=True, **kw)


def ball_at(*xy):
    return torch.tensor([[x, y, 0.08] for x, y in xy])


def polar(d, deg, start=(0.0, 0.0)):
    a = math.radians(deg)
    return (start[0] + d * math.cos(a), start[1] + d * math.sin(a))


def test_velocity_to_ball_and_ball_velocity_forward():
    v = torch.tensor([[0.5, 0.2, 0.0], [0.5, 0.2, 0.0]])
    s = kick_state(lin_vel_world=v, ball_pos=ball_at((0.175, 0.0), (1.0, 1.0)))
    assert REWARDS["velocity_to_ball"](s).tolist() == pytest.approx([0.5, 0.7 / math.sqrt(2)])
    assert REWARDS["velocity_to_ball"](s, max_speed=0.3).tolist() == pytest.approx([0.3, 0.3])
    # the 2nd ball has left its start (0.175, 0): after the kick, walking to it earns nothing
    assert REWARDS["velocity_to_ball"](s, until_kicked=0.1).tolist() == pytest.approx([0.5, 0.0])
    s = kick_state(ball_pos=ball_at((0.2, 0.0), (1.0, 1.0)), ball_vel=torch.tensor([[1.0, 0.3, 0], [1.0, 0.3, 0]]))
    assert REWARDS["ball_velocity_forward"](s).tolist() == pytest.approx([1.0, -0.3])  # goal below the 2nd ball
    # along the start -> goal line (+x from the ball's start at (0.175, 0)): past the goal still forward
    assert REWARDS["ball_velocity_forward"](s, from_start=True).tolist() == pytest.approx([1.0, 1.0])
    assert REWARDS["ball_velocity_forward"](s, min_speed=0.0).tolist() == pytest.approx([1.0, 0.0])


def test_ground_counts_sole_corners():
    contact = torch.tensor([[1.0] * 8, [1.0] * 4 + [-1.0] * 4])
    assert REWARDS["ground"](kick_state(foot_contact=contact)).tolist() == [8.0, 0.0]


def test_after_kick_terms_start_once_the_ball_has_moved():
    s = kick_state(ball_pos=ball_at((0.225, 0.0), (0.375, 0.0)),  # moved 0.05 m | 0.2 m
                   torso_pos=torch.tensor([[0, 0, 0.3], [0, 0, 0.3]]),
                   lin_vel_world=torch.tensor([[0.3, 0.4, 0.0]] * 2), ang_vel=torch.tensor([[0, 0, 1.2]] * 2))
    s.joint_pos[:, 0] += 0.3
    s.joint_pos[:, 7] -= 0.4
    assert REWARDS["height_after_kick"](s, target=0.325, distance=0.1).tolist() == pytest.approx([0.0, 0.025])
    assert REWARDS["velocity_after_kick"](s, distance=0.1).tolist() == pytest.approx([0.0, 0.5])
    assert REWARDS["velocity_after_kick"](s, distance=0.1, angular=True).tolist() == pytest.approx([0.0, 1.3])
    assert REWARDS["velocity_after_kick"](s, distance=0.01).tolist() == pytest.approx([0.5, 0.5])
    assert REWARDS["posture_after_kick"](s, distance=0.1).tolist() == pytest.approx([0.0, 0.5])


def test_win_pays_the_time_left_and_death_its_scale():
    s = kick_state(ball_pos=ball_at((1.05, 0.0), (1.05, 0.0)), episode_step=torch.tensor([0, 900]))
    assert REWARDS["win"](s, radius=0.1, episode_length_s=15.0).tolist() == pytest.approx([100.0, 50.0])
    assert REWARDS["win"](s, radius=0.1, time_scaled=False).tolist() == pytest.approx([100.0, 100.0])
    assert REWARDS["win"](s, radius=0.04).tolist() == [0.0, 0.0]
    assert TERMINATIONS["ball_in_goal"](s, radius=0.1).tolist() == [True, True]
    assert TERMINATIONS["ball_in_goal"](s, radius=0.04).tolist() == [False, False]
    fallen = kick_state(torso_pos=torch.tensor([[0, 0, 0.32], [0, 0, 0.2]]))
    assert REWARDS["death"](fallen, scale=2.5).tolist() == [0.0, 2.5]
    assert REWARDS["death"](fallen).tolist() == [0.0, 1.0]


def test_out_of_bound_and_too_far_terms():
    s = kick_state(ball_pos=ball_at(polar(0.3, 30, (0.175, 0)), polar(0.3, 5, (0.175, 0))))
    assert TERMINATIONS["ball_out_of_bound"](s, mode="vector", bound=0.3).tolist() == [True, False]
    assert REWARDS["ball_out_of_bound"](s, mode="vector", bound=0.3).tolist() == [1.0, 0.0]
    assert TERMINATIONS["ball_out_of_bound"](s, mode="vector", bound=0.6).tolist() == [False, False]
    with pytest.raises(ValueError, match="mode must be one of"):
        TERMINATIONS["ball_out_of_bound"](s, mode="sideways", bound=0.3)
    far = kick_state(torso_pos=torch.tensor([[0.6, 0, 0.3], [0.2, 0, 0.3]]),
                     joint_vel=torch.tensor([[3.0, 4.0] + [0.0] * 16] * 2))
    assert REWARDS["too_far"](far, distance=0.5).tolist() == [1.0, 0.0]
    assert TERMINATIONS["too_far"](far, distance=0.5).tolist() == [True, False]
    assert REWARDS["dof_velocity"](far).tolist() == pytest.approx([5.0, 5.0])


def bound(mode, points, start=(0.0, 0.0), goal=(1.0, 0.0), **kw):
    n = len(points)
    return BOUNDS[mode](torch.tensor([start] * n), torch.tensor(points), torch.tensor([goal] * n), **kw).tolist()


def test_vector_bound_on_known_angles():
    pts = [polar(0.5, 10), polar(0.5, 20), polar(0.5, -20), polar(0.01, 90), polar(0.5, 180)]
    assert bound("vector", pts, bound=0.3) == [False, True, True, False, True]  # 0.3 rad = 17.2 deg
    assert direction_error(torch.zeros(1, 2), torch.tensor([polar(0.5, -20)]), torch.tensor([[1.0, 0]])).item() \
        == pytest.approx(math.radians(20))
    assert bound("variable", pts, bound=0.3) == bound("vector", pts, bound=0.3)


def test_fixed_bound_uses_the_bearing_of_the_goal_from_the_ball():
    pts = [(0.5, 0.0), (0.5, 0.1), (1.0, 0.2)]  # on the line | 11.3 deg off | level with the goal
    change = bearing_change(torch.zeros(3, 2), torch.tensor(pts), torch.tensor([[1.0, 0.0]] * 3))
    assert change.tolist() == pytest.approx([0.0, math.atan2(0.1, 0.5), math.pi / 2])
    assert bound("fixed", pts, bound=0.1) == [False, True, True]
    assert bound("fixed", pts, bound=0.3) == [False, False, True]


def test_distance_bound_shrinks_with_travel_and_stops_at_the_checkpoint():
    # allowed angle max(bound, atan(width / d)): 45 deg at 0.1 m, 11.3 deg at 0.5 m, bound (5.7) at 2 m
    pts = [polar(0.1, 40), polar(0.5, 40), polar(0.5, 10), polar(2.0, 5), polar(2.0, 7)]
    assert bound("distance", pts, bound=0.1, width=0.1) == [False, True, False, False, True]
    assert bound("distance", pts, bound=0.1, width=0.1, checkpoint=0.4) == [False, False, False, False, False]


def test_kick_env_specs_and_reset_places_ball_and_goal():
    env = bezlab.make_env("kick", 3, seed=0)
    check_env_specs(env)
    env.reset()
    s = env.state
    assert s.ball_pos.tolist() == [pytest.approx([0.175, 0.0, C.BALL_RADIUS], abs=1e-4)] * 3
    assert env.goal_xy.tolist() == [[1.0, 0.0]] * 3
    assert env.sim.mocap_pos[:, 0, :2].tolist() == [[1.0, 0.0]] * 3  # the goal marker
    assert env.obs_dim == 18 + 18 + 3 + 3 + 2 + 2
    out, _ = zero_step(env, env.reset(), 60)  # standing still: the ball stays, nothing ends
    assert not out["next", "done"].any()
    assert (env.state.ball_pos[:, :2] - env.ball_start_xy).norm(dim=-1).max() < 0.01


def test_ball_and_goal_turn_with_the_robot_and_noise_stays_in_range():
    env = bezlab.make_env("kick", 8, ["task.reset.yaw_range=3.0", "task.params.ball_noise=0.03",
                                      "task.params.ball_lateral=-0.03"], seed=1)
    env.reset()
    h = env.start_heading
    fwd, left = torch.stack([h.cos(), h.sin()], -1), torch.stack([-h.sin(), h.cos()], -1)
    rel = env.ball_start_xy - env.start_xy
    assert (rel * fwd).sum(-1).tolist() == pytest.approx([0.175] * 8, abs=1e-5)
    lateral = (rel * left).sum(-1)
    assert ((lateral >= -0.06 - 1e-6) & (lateral <= 1e-6)).all() and lateral.std() > 0.005
    goal = env.goal_xy - env.start_xy
    assert (goal * fwd).sum(-1).tolist() == pytest.approx([1.0] * 8, abs=1e-5)
    assert (goal * left).sum(-1).abs().max() < 1e-5
    assert torch.allclose(env.state.ball_pos[:, :2], env.ball_start_xy, atol=1e-4)


def test_variable_bound_follows_the_task_param():
    env = bezlab.make_env("kick", 2, seed=0, task={
        "terminations": {"ball_out_of_bound": {"mode": "variable"}},
        "rewards": {"ball_out_of_bound": {"weight": -1.0, "mode": "variable"}}})
    def bounds():
        return [t.params["bound"] for t in env.term_terms + env.reward_terms if t.name == "ball_out_of_bound"]
    assert bounds() == [pytest.approx(1.5708)] * 2  # task.params.bound
    env.set_param("task.params.bound", 0.2)  # a curriculum schedule
    assert bounds() == [pytest.approx(0.2)] * 2
    env.task.cfg["bound"] = 0.35  # written directly: taken at the next reset
    env.reset()
    assert bounds() == [pytest.approx(0.35)] * 2
    with pytest.raises(ValueError, match="bound must be positive"):
        env.set_param("task.params.bound", -1.0)


def test_config_lists_every_kick_term_and_resolves_interpolations():
    cfg = env_config("kick", 1).task
    assert {n: cfg.rewards[n].weight for n in ("velocity_to_ball", "ball_velocity_forward")} == \
        {"velocity_to_ball": 1.0, "ball_velocity_forward": 1.0}
    for name in ("ground", "height_after_kick", "velocity_after_kick", "posture_after_kick", "win", "death",
                 "ball_out_of_bound", "too_far", "dof_velocity"):
        assert cfg.rewards[name].weight == 0.0
    env = bezlab.make_env("kick", 1, ["task.params.goal_radius=0.2"], task={"rewards": {"win": {"weight": 1.0}}})
    win = next(t for t in env.reward_terms if t.name == "win")
    assert win.params["radius"] == 0.2 and win.params["episode_length_s"] == 15.0
    assert next(t for t in env.term_terms if t.name == "ball_in_goal").params["radius"] == 0.2
