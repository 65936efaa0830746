import numpy as np
import pytest
import torch

from bezlab.motion import (AMP_OBS_DIM, AMP_OBS_SLICES, BezKinematics, MotionClip, TransitionSampler,
                           amp_observation_from_sim, available_clips, check_clip, load_clip, validate_clip)
from bezlab.motion.kinematics import quat_from_axis_angle, quat_mul
from bezlab.robot import constants as C

FPS = 120.0


@pytest.fixture(scope="module")
def jump():
    return load_clip("jump")


@pytest.fixture(scope="module")
def walk():
    return load_clip("walk")


def standing_clip(n=30, **changes) -> MotionClip:
    """The ready pose, standing still on the floor."""
    joints = np.tile(C.ready_pose_vector(), (n, 1))
    root = np.tile([0.0, 0.0, C.READY_TORSO_HEIGHT + 1e-4], (n, 1))
    quat = np.tile([1.0, 0, 0, 0], (n, 1))
    return MotionClip(FPS, changes.get("root_pos", root), quat, changes.get("joint_pos", joints), name="test")


def test_builtin_clips_load_and_pass_the_validator(jump, walk):
    assert {"jump", "walk"} <= set(available_clips())
    for clip in (jump, walk):
        assert clip.joint_names == C.JOINT_NAMES
        assert clip.fps == FPS and clip.key_pos.shape == (clip.num_frames, 4, 3)
        assert validate_clip(clip) == []
        check_clip(clip)
        load_clip(clip.name, check=True)
    kin = jump.kinematics()
    airborne = (kin.corners(jump.qpos())[..., 2] > 0.001).all(axis=1)
    assert airborne.sum() >= 5  # the ballistic check had frames to look at
    assert not (kin.corners(walk.qpos())[..., 2] > 0.001).all(axis=1).any()
    assert walk.root_pos[-1, 0] - walk.root_pos[0, 0] > 0.2


def test_standing_clip_is_plausible():
    assert validate_clip(standing_clip()) == []


def test_wrong_joint_names_are_refused_with_the_names():
    clip = standing_clip()
    names = list(C.JOINT_NAMES)
    names[7] = "left_knee"
    with pytest.raises(ValueError, match=r"unknown joints \['left_knee'\].*missing joints \['left_leg_motor_3'\]"):
        MotionClip(FPS, clip.root_pos, clip.root_quat, clip.joint_pos, joint_names=names)
    names = list(C.JOINT_NAMES)
    names[0], names[1] = names[1], names[0]
    with pytest.raises(ValueError, match="out of order"):
        MotionClip(FPS, clip.root_pos, clip.root_quat, clip.joint_pos, joint_names=names)


def test_nan_is_refused_naming_joint_and_frame():
    joints = np.tile(C.ready_pose_vector(), (30, 1))
    joints[5, C.joint_index("left_arm_motor_1")] = np.nan
    clip = standing_clip(joint_pos=joints)
    problems = validate_clip(clip)
    assert problems and all(p.check == "finite" for p in problems)
    assert any("left_arm_motor_1" in p.message and "frame 5" in p.message for p in problems)
    with pytest.raises(ValueError, match="not finite"):
        check_clip(clip)


def test_too_fast_joint_names_servo_and_speed():
    joints = np.tile(C.ready_pose_vector(), (30, 1))
    knee = C.joint_index("left_leg_motor_3")
    joints[:, knee] -= np.linspace(0, 0.1 * 29, 30).clip(0, 1.0)  # 0.1 rad per frame = 12 rad/s
    elbow = C.joint_index("right_arm_motor_1")
    joints[:, elbow] += 0.3 * np.sin(np.arange(30) / 2)  # ~18 rad/s peak
    problems = validate_clip(standing_clip(joint_pos=joints))
    speed = [p for p in problems if p.check == "servo_speed"]
    assert {p.joint for p in speed} == {"left_leg_motor_3", "right_arm_motor_1"}
    knee_msg = next(p.message for p in speed if p.joint == "left_leg_motor_3")
    assert "MX-28" in knee_msg and "12.00 rad/s" in knee_msg and "5.76" in knee_msg
    assert "AX-12" in next(p.message for p in speed if p.joint == "right_arm_motor_1")
    with pytest.raises(ValueError, match="left_leg_motor_3 moves at"):
        check_clip(standing_clip(joint_pos=joints))


def test_joint_limit_penetration_slip_and_flight_are_caught():
    joints = np.tile(C.ready_pose_vector(), (30, 1))
    joints[10:, C.joint_index("right_leg_motor_3")] = 0.0
    joints[10:, C.joint_index("head_motor_0")] = 2.0  # beyond pi/2
    checks = {p.check: p for p in validate_clip(standing_clip(joint_pos=joints), max_joint_acc=1e9, speed_margin=1e3)}
    assert checks["joint_limits"].joint == "head_motor_0"
    root = np.tile([0.0, 0.0, C.READY_TORSO_HEIGHT - 0.01], (30, 1))
    assert "floor_penetration" in {p.check for p in validate_clip(standing_clip(root_pos=root))}
    root = np.tile([0.0, 0.0, C.READY_TORSO_HEIGHT + 1e-4], (30, 1))
    root[:, 0] = 0.2 * np.arange(30) / FPS  # sliding along at 0.2 m/s with the feet down
    slip = [p for p in validate_clip(standing_clip(root_pos=root)) if p.check == "foot_slip"]
    assert len(slip) == 8 and "0.200 m/s" in slip[0].message
    root = np.tile([0.0, 0.0, C.READY_TORSO_HEIGHT + 0.02], (30, 1))  # hovering 2 cm up
    flight = [p for p in validate_clip(standing_clip(root_pos=root)) if p.check == "ballistic_flight"]
    assert flight and "along z" in flight[0].message


def test_interpolation_and_sampler_match_the_clip_at_frame_times(jump):
    i = np.array([0, 5, 117, 130, jump.num_frames - 2])
    f = jump.at(i / jump.fps)
    assert np.allclose(f.joint_pos, jump.joint_pos[i]) and np.allclose(f.key_pos, jump.key_pos[i])
    assert np.allclose(np.abs((f.root_quat * jump.root_quat[i]).sum(-1)), 1.0)
    mid = jump.at((i + 0.5) / jump.fps)
    assert np.allclose(mid.root_pos, (jump.root_pos[i] + jump.root_pos[i + 1]) / 2)
    sampler = TransitionSampler([jump], dt=1 / jump.fps, k=2, seed=0)
    w = sampler.windows(np.zeros(len(i), dtype=int), i / jump.fps, flatten=False)
    obs = jump.amp_observations()
    assert torch.allclose(w[:, 0], obs[i], atol=1e-5) and torch.allclose(w[:, 1], obs[i + 1], atol=1e-5)
    batch = TransitionSampler(["jump", "walk"], k=3, seed=1).sample(64)
    assert batch.shape == (64, 3 * AMP_OBS_DIM) and batch.dtype == torch.float32 and torch.isfinite(batch).all()
    assert torch.equal(TransitionSampler("walk", seed=3).sample(8), TransitionSampler("walk", seed=3).sample(8))


def test_amp_observation_ignores_position_and_heading(walk):
    yaw = quat_from_axis_angle([0, 0, 1], 1.2)
    R = np.array([[np.cos(1.2), -np.sin(1.2), 0], [np.sin(1.2), np.cos(1.2), 0], [0, 0, 1]])
    moved = MotionClip(walk.fps, walk.root_pos @ R.T + [1.0, -2.0, 0.0], quat_mul(yaw, walk.root_quat),
                       walk.joint_pos)
    assert torch.allclose(moved.amp_observations(torch.float64), walk.amp_observations(torch.float64), atol=1e-9)
    obs = walk.amp_observations(torch.float64)
    assert torch.allclose(obs[:, AMP_OBS_SLICES["root_height"]].squeeze(-1), torch.from_numpy(walk.root_pos[:, 2]))


@pytest.mark.parametrize("with_ball", [False, True])
def test_clip_replayed_in_bezsim_gives_the_same_observations(jump, with_ball):
    from bezlab.envs.factory import env_config
    from bezlab.envs.sim import BezSim, build_model
    cfg = env_config("walk", 1)
    model = build_model(cfg.robot, cfg.sim, with_ball=with_ball)
    frames = np.array([0, 60, 110, 116, 119, 121, 124, 128, 140, 200])  # stand, crouch, push, flight, land
    sim = BezSim(model, len(frames), int(cfg.sim.substeps), nthread=1)
    kin = BezKinematics(model)
    sim.qpos[:] = kin.qpos(jump.root_pos[frames], jump.root_quat[frames], jump.joint_pos[frames])
    sim.qvel[:] = jump.qvel(model)[frames]
    qpos, qvel = jump.state_at(frames / jump.fps, model)  # the same state, as for reference-state resets
    assert np.allclose(qpos, sim.qpos) and np.allclose(qvel, sim.qvel)
    sim.batch.forward()
    expected = jump.amp_observations(torch.float64)[frames]
    got = amp_observation_from_sim(sim, dtype=torch.float64)
    assert got.shape == (len(frames), AMP_OBS_DIM)
    assert torch.allclose(got, expected, atol=1e-5)
    # MuJoCo's own forward kinematics (xpos after the forward call) agrees with bezlab's
    assert torch.allclose(amp_observation_from_sim(sim, source="xpos", dtype=torch.float64), expected, atol=1e-5)


def test_save_load_roundtrip(tmp_path, walk):
    path = walk.save(tmp_path / "w")
    back = load_clip(path)
    for field in ("root_pos", "root_quat", "joint_pos", "joint_vel", "root_lin_vel", "root_ang_vel", "key_pos"):
        assert np.array_equal(getattr(back, field), getattr(walk, field))
    assert back.name == "walk" and back.meta == walk.meta
    with pytest.raises(ValueError, match="built-in clips"):
        load_clip("moonwalk")


def test_make_clips_reproduces_the_jump(jump):
    from bezlab.motion.make_clips import make_jump
    assert np.allclose(make_jump().joint_pos, jump.joint_pos, atol=1e-8)


def test_observations_of_a_stepping_env():
    import bezlab
    from bezlab.motion import amp_observation_from_state
    env = bezlab.make_env("walk", 3, seed=0)
    td = env.reset()
    for _ in range(3):
        td["action"] = 0.3 * torch.randn(3, 18)
        td = env.step_mdp(env.step(td))
    obs = amp_observation_from_sim(env.sim)
    assert obs.shape == (3, AMP_OBS_DIM) and torch.isfinite(obs).all()
    assert torch.allclose(amp_observation_from_state(env.state, env.sim.model), obs, atol=1e-4)


def test_the_validator_judges_a_clip_against_the_active_robot_profile():
    from bezlab.envs.factory import compose_config
    from bezlab.motion.clip import MotionClip, load_clip
    from bezlab.motion.validate import validate_clip

    walk = load_clip("walk")
    fast = MotionClip(fps=walk.fps * 1.5, joint_names=walk.joint_names, root_pos=walk.root_pos,
                      root_quat=walk.root_quat, joint_pos=walk.joint_pos, name="walk_x1.5")  # 1.26 x no-load
    default = compose_config("env", []).robot
    thesis = compose_config("env", ["robot=thesis_pd"]).robot
    assert [p.check for p in validate_clip(walk, robot=default)] == []
    refused = {p.check for p in validate_clip(fast, robot=default)}
    assert "servo_speed" in refused
    assert "servo_speed" not in {p.check for p in validate_clip(fast, robot=thesis)}  # no torque-speed line
    assert any("mx28" in str(p) for p in validate_clip(fast, robot=default) if p.check == "servo_speed")


def test_a_limit_to_limit_flip_is_a_continuity_problem():
    from bezlab.motion.clip import MotionClip, load_clip
    from bezlab.motion.validate import validate_clip

    walk = load_clip("walk")
    q = walk.joint_pos.copy()
    j = list(walk.joint_names).index("left_leg_motor_2")
    q[40:, j] += 1.0  # the hip pitch snaps by 1 rad between frames 39 and 40
    flipped = MotionClip(fps=walk.fps, joint_names=walk.joint_names, root_pos=walk.root_pos,
                         root_quat=walk.root_quat, joint_pos=q, name="flipped")
    (jump,) = [p for p in validate_clip(flipped) if p.check == "continuity"]
    assert jump.joint == "left_leg_motor_2" and jump.frame == 39 and "1.00 rad" in jump.message
    assert not [p for p in validate_clip(walk) if p.check == "continuity"]
    from bezlab.motion.validate import check_clip

    with pytest.raises(ValueError, match=r"\[continuity\] left_leg_motor_2 jumps 1.00 rad between frame 39 "
                                         r"\(t=[\d.]+ s\) and the next frame \(a flip; the bound is 0.50 rad\)"):
        check_clip(flipped)
