"""Reward, termination and observation terms on hand-built states."""

import math

import pytest
import torch
from tensordict import TensorDict

from bezlab.envs.state import BezState, quat_rotate, quat_rotate_inverse, rotation_matrix, to_body
from bezlab.envs.terms import OBSERVATIONS, REWARDS, TERMINATIONS
from bezlab.envs.factory import env_config
from bezlab.robot import constants as C
from helpers import standing_state


def state(n=2, **kw):
    return standing_state(n, **kw)


def test_velocity_forward_projects_velocity_on_goal_direction():
    s = state(lin_vel_world=torch.tensor([[0.5, 0.2, 0.0], [0.5, 0.2, 0.0]]),
              goal_xy=torch.tensor([[1.0, 0.0], [0.0, 3.0]]))
    assert REWARDS["velocity_forward"](s).tolist() == pytest.approx([0.5, 0.2])
    s = state(lin_vel_world=s.lin_vel_world, goal_xy=torch.tensor([[-2.0, 0.0], [3.0, 3.0]]))
    assert REWARDS["velocity_forward"](s).tolist() == pytest.approx([-0.5, 0.7 / math.sqrt(2)])


def test_overspeed_is_the_speed_toward_the_goal_past_its_cap():
    s = state(lin_vel_world=torch.tensor([[1.5, 0.0, 0.0], [0.5, 0.0, 0.0]]),
              goal_xy=torch.tensor([[2.0, 0.0], [2.0, 0.0]]))
    assert REWARDS["overspeed"](s, max_speed=1.1).tolist() == pytest.approx([0.4, 0.0])
    away = state(1, lin_vel_world=torch.tensor([[-1.5, 0.0, 0.0]]), goal_xy=torch.tensor([[2.0, 0.0]]))
    assert REWARDS["overspeed"](away, max_speed=1.1).tolist() == [0.0]  # walking away is not overspeed


def test_start_speed_pays_the_capped_speed_toward_the_goal_in_the_first_seconds_only():
    s = state(lin_vel_world=torch.tensor([[1.5, 0.0, 0.0], [1.5, 0.0, 0.0]]),
              goal_xy=torch.tensor([[2.0, 0.0], [2.0, 0.0]]), episode_step=torch.tensor([30, 90]))
    s.dt = 1 / 60  # 0.5 s and 1.5 s into the episode
    assert REWARDS["start_speed"](s, seconds=1.0, max_speed=1.25).tolist() == pytest.approx([1.25, 0.0])
    assert REWARDS["start_speed"](s, seconds=2.0).tolist() == pytest.approx([1.5, 1.5])


def test_upright_posture_height_fall_goal():
    tilted = state(gravity=torch.tensor([[0, 0, -1.0], [-1.0, 0, 0]]))
    assert REWARDS["upright"](tilted).tolist() == pytest.approx([1.0, 0.0])
    bent = state()
    bent.joint_pos[1, 0] += 0.3
    bent.joint_pos[1, 7] -= 0.4
    assert REWARDS["posture"](bent).tolist() == pytest.approx([0.0, 0.25])
    low = state(torso_pos=torch.tensor([[0, 0, 0.325], [0, 0, 0.2]]))
    assert REWARDS["height"](low, target=0.325).tolist() == pytest.approx([0.0, 0.125])
    assert REWARDS["fall"](low, height=0.275).tolist() == [0.0, 1.0]
    assert TERMINATIONS["fall"](low, height=0.275).tolist() == [False, True]
    near = state(goal_xy=torch.tensor([[0.05, 0.0], [0.5, 0.0]]))
    assert REWARDS["goal_reached"](near, distance=0.1).tolist() == [1.0, 0.0]
    assert TERMINATIONS["goal_reached"](near, distance=0.1).tolist() == [True, False]
    far = state(torso_pos=torch.tensor([[3.5, 0, 0.3], [1.0, 0, 0.3]]))
    assert TERMINATIONS["too_far"](far, distance=3.0).tolist() == [True, False]


def test_airborne_only_when_no_corner_touches():
    s = state(n=3, foot_contact=torch.tensor([[-1.0] * 8, [-1.0] * 7 + [1.0], [1.0] * 8]))
    assert REWARDS["airborne"](s).tolist() == [1.0, 0.0, 0.0]


def test_action_l2_is_the_squared_action():
    s = state(n=2, action=torch.tensor([[0.0] * 18, [1.0, -0.5] + [0.0] * 16]))
    assert REWARDS["action_l2"](s).tolist() == pytest.approx([0.0, 1.25])


def test_flat_orientation_is_the_squared_sine_of_the_tilt():
    tilt = torch.tensor([0.0, 0.3, math.pi / 2])  # upright, leaning 0.3 rad forward, lying
    g = torch.stack([torch.sin(tilt), torch.zeros(3), -torch.cos(tilt)], -1)
    assert REWARDS["flat_orientation"](state(n=3, gravity=g)).tolist() == pytest.approx(
        [0.0, math.sin(0.3) ** 2, 1.0], abs=1e-6)


def test_action_saturated_is_the_share_of_joints_at_the_bound():
    s = state(n=3, action=torch.tensor([[0.0] * 18, [1.0, -0.995] + [0.5] * 16, [-1.0] * 18]))
    assert REWARDS["action_saturated"](s).tolist() == pytest.approx([0.0, 2 / 18, 1.0])
    assert REWARDS["action_saturated"](s, bound=0.4).tolist() == pytest.approx([0.0, 1.0, 1.0])


def test_foot_clearance_pays_the_swing_foot_in_single_support_only():
    # left foot lifted 1.5 cm / 4 cm (its lowest corner counts), right down; both down; both up
    left_up = lambda z: [z, z + 0.01, z, z + 0.02] + [0.0] * 4  # noqa: E731
    heights = torch.tensor([left_up(0.015), left_up(0.04), [0.0] * 8, [0.05] * 8])
    contact = torch.where(heights < 0.004, 1.0, -1.0)
    s = state(n=4, sole_height=heights, foot_contact=contact)
    assert REWARDS["foot_clearance"](s, height=0.03).tolist() == pytest.approx([0.5, 1.0, 0.0, 0.0])
    swap = [4, 5, 6, 7, 0, 1, 2, 3]  # the same, right foot lifted
    right_up = state(n=1, sole_height=heights[:1, swap], foot_contact=contact[:1, swap])
    assert REWARDS["foot_clearance"](right_up, height=0.03).tolist() == pytest.approx([0.5])


def test_sole_height_is_the_corners_height_in_the_env():
    import bezlab

    env = bezlab.make_env("walk", 2, overrides=["task.rewards.foot_clearance.weight=1.0"])
    env.reset()
    s = env.state
    assert s.sole_height.shape == (2, 8) and s.sole_height.abs().max() < 0.01  # standing: soles on the floor
    assert torch.equal(s.foot_contact, torch.where(s.sole_height < env.contact_height, 1.0, -1.0))


def test_feet_air_time_pays_each_landing_its_air_time_and_forgets_on_reset():
    """A class term with state: robot 0 lifts its left foot for 30 steps (0.25 s) and lands;
    robot 1 does the same but is reset in the middle, so its landing counts only what followed."""
    term = REWARDS.bind("feet_air_time", {"threshold": 0.1}, "task.rewards")
    down, left_up = [1.0] * 8, [-1.0] * 4 + [1.0] * 4
    contact = lambda *rows: state(n=2, foot_contact=torch.tensor(rows))
    assert term(contact(down, down)).tolist() == [0.0, 0.0]
    for step in range(30):
        assert term(contact(left_up, left_up)).tolist() == [0.0, 0.0]  # nothing until a foot lands
        if step == 19:
            term.reset(torch.tensor([1]))  # robot 1 starts a new episode in the air
    dt = state().dt
    assert term(contact(down, down)).tolist() == pytest.approx([30 * dt - 0.1, 10 * dt - 0.1])
    assert term(contact(down, down)).tolist() == [0.0, 0.0]  # one landing, paid once


def test_action_rate_and_torque():
    s = state(action=torch.tensor([[1.0] * 18, [0.0] * 18]), joint_torque=torch.full((2, 18), 0.5))
    assert REWARDS["action_rate"](s).tolist() == pytest.approx([18.0, 0.0])
    assert REWARDS["torque"](s).tolist() == pytest.approx([4.5, 4.5])


def test_torque_reserve_pays_only_for_the_torque_above_its_share_of_stall():
    stall = torch.full((2, 18), 2.5)
    torque = torch.zeros(2, 18)
    torque[0, :9] = -2.5  # half the servos at stall (either sign)
    torque[1, :] = 1.9    # every servo just under 0.8 of stall...
    torque[1, 0] = 2.25   # ...but one at 0.9: half of the reserve used
    s = state(joint_torque=torque, stall_torque=stall)
    assert REWARDS["torque_reserve"](s).tolist() == pytest.approx([0.5, 0.5 / 18])
    assert REWARDS["torque_reserve"](s, share=0.5).tolist() == pytest.approx([0.5, (0.8 + 17 * 0.52) / 18], rel=1e-5)


def test_the_stall_torque_is_the_profiles_not_the_episodes_draw():
    import bezlab

    tired = bezlab.make_env("walk", 2, ["robot.servo.legs.torque_scale=0.8", "randomization=servos"], seed=0)
    tired.reset()
    legs = [C.joint_index(j) for j in C.ACTUATOR_GROUPS["legs"]]
    assert tired.state.stall_torque.shape == (2, 18)
    nominal = bezlab.make_env("walk", 1, seed=0)
    nominal.reset()
    torch.testing.assert_close(tired.state.stall_torque[:, legs], 0.8 * nominal.state.stall_torque[:, legs].expand(2, -1))


def test_goal_direction_in_heading_frame():
    yaw = math.pi / 2  # facing +y
    q = torch.tensor([[1.0, 0, 0, 0], [math.cos(yaw / 2), 0, 0, math.sin(yaw / 2)]])
    s = state(torso_quat=q, goal_xy=torch.tensor([[2.0, 0.0], [0.0, 2.0]]))
    assert OBSERVATIONS["goal_dir"](s).tolist() == [pytest.approx([1.0, 0.0], abs=1e-6)] * 2
    s = state(torso_quat=q, goal_xy=torch.tensor([[0.0, 2.0], [2.0, 0.0]]))  # to the left / right
    assert OBSERVATIONS["goal_dir"](s)[0].tolist() == pytest.approx([0.0, 1.0], abs=1e-6)
    assert OBSERVATIONS["goal_dir"](s)[1].tolist() == pytest.approx([0.0, -1.0], abs=1e-6)


def test_quaternion_rotations_are_inverse():
    q = torch.nn.functional.normalize(torch.tensor([[0.9, 0.1, -0.3, 0.2]]), dim=-1)
    v = torch.tensor([[0.3, -1.0, 2.0]])
    assert torch.allclose(quat_rotate_inverse(q, quat_rotate(q, v)), v, atol=1e-6)


def test_rotation_matrix_agrees_with_quaternion_rotation():
    q = torch.nn.functional.normalize(torch.randn(64, 4, generator=torch.Generator().manual_seed(0)), dim=-1)
    v = torch.randn(64, 3, generator=torch.Generator().manual_seed(1))
    rot = rotation_matrix(q)
    assert torch.allclose(torch.bmm(rot, v[:, :, None])[:, :, 0], quat_rotate(q, v), atol=1e-5)
    assert torch.allclose(to_body(rot, v), quat_rotate_inverse(q, v), atol=1e-5)
    s = BezState(torso_quat=q)  # gravity and heading follow from the quaternion alone
    assert torch.allclose(s.gravity, quat_rotate_inverse(q, torch.tensor([[0, 0, -1.0]]).expand(64, 3)), atol=1e-5)
    w, x, y, z = q.unbind(-1)
    assert torch.allclose(s.heading, torch.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)), atol=1e-5)


def test_imu_noise_in_config_is_the_thesis_percentage_of_full_scale():
    obs = env_config("walk", 1).task.observations
    assert obs.ang_vel.noise == pytest.approx(C.GYRO_NOISE_FRACTION * C.GYRO_FULL_SCALE, rel=1e-3)
    assert obs.imu_accel.noise == pytest.approx(C.ACCEL_NOISE_FRACTION * C.ACCEL_FULL_SCALE, rel=1e-3)


def test_imu_at_rest_reads_one_g_up_and_no_rotation():
    import bezlab
    from helpers import zero_step

    env = bezlab.make_env("walk", 2, seed=0)
    zero_step(env, env.reset(), 240)
    s = env.state
    assert s.accel[:, 2].tolist() == pytest.approx([9.81, 9.81], abs=0.3)  # standing still: +1 g up
    assert s.ang_vel.abs().max() < 0.05


def test_the_env_resets_a_stateful_term_with_its_robots():
    import bezlab

    env = bezlab.make_env("walk", 2, overrides=["task.rewards.feet_air_time.weight=1.0"])
    env.rollout(3, break_when_any_done=False)
    term = next(t for t in env.reward_terms if t.name == "feet_air_time")
    term.fn.air_time.fill_(1.0)
    env.reset()
    assert term.fn.air_time.tolist() == [[0.0, 0.0], [0.0, 0.0]]


def test_one_fall_height_moves_every_fall_term_of_a_task():
    import bezlab

    env = bezlab.make_env("walk", 2, overrides=["task.fall_height=0.25"])
    assert env.fall_height == 0.25
    heights = {t.name: t.params["height"] for t in [*env.reward_terms, *env.term_terms] if "height" in t.params}
    assert heights == {"fall": 0.25}  # the reward and the termination of the same name
    assert [t.params["height"] for t in env.reward_terms if t.name == "fall"] == [0.25]


def test_binding_leaves_zero_weight_rewards_out_but_still_checks_their_params():
    from bezlab.envs.terms import binding

    task = {"rewards": {"alive": {"weight": 0.5}, "upright": {"weight": 0.0}, "torque": {"weight": 0.0}},
            "keep_rewards": ["torque"]}
    terms, weights = binding.rewards(task)
    assert [t.name for t in terms] == ["alive", "torque"] and weights == [0.5, 0.0]
    with pytest.raises(ValueError, match="task.rewards.upright"):  # off, yet a typo in it is an error
        binding.rewards({"rewards": {"upright": {"weight": 0.0, "no_such_param": 1}}})
    with pytest.raises(ValueError, match=r"task.keep_rewards names \['nope'\]"):
        binding.rewards({**task, "keep_rewards": ["nope"]})
    terms, time_out = binding.terminations({"terminations": {"fall": {"height": 0.2}, "goal_reached": {
        "distance": 0.1, "time_out": True}, "too_far": None}})
    assert [t.name for t in terms] == ["fall", "goal_reached"] and time_out == [False, True]


def test_servo_error_history_keeps_one_entry_per_control_step_and_restarts_with_its_robot():
    import bezlab

    env = bezlab.make_env("walk", 2, overrides=["+task.observations.servo_error_history={steps: 3, scale: 0.05}"])
    start = sum(env.obs_sizes[:-1])
    history = lambda td: td["observation"][:, start:].view(2, 3, 18)  # noqa: E731  newest first
    td = env.reset()
    seen = []
    for value in (0.5, -0.5):
        td["action"] = torch.full((2, 18), value)
        td = env.step_mdp(env.step(td))
        s = env.state
        now = (s.joint_target - s.joint_pos) / 0.05
        assert torch.allclose(history(td)[:, 0], now)  # the newest entry is this step's error
        seen.append(now)
    assert torch.allclose(history(td)[:, 1], seen[0])  # and the one before moved down one place
    before = history(td).clone()
    # the env's own reset of robot 0 reads every robot's observation again in the same step
    after = history(env._reset(TensorDict({"_reset": torch.tensor([[True], [False]])}, batch_size=[2])))
    assert torch.equal(after[1], before[1])  # read again in the same step: robot 1's history stays
    assert torch.allclose(after[0], after[0, :1].expand(3, 18))  # robot 0's refills with its new start
    assert not torch.allclose(after[0], before[0])
    with pytest.raises(ValueError, match="servo_error_history.steps must be an integer >= 1"):
        bezlab.make_env("walk", 1, overrides=["+task.observations.servo_error_history={steps: 0}"])
