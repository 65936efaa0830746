"""Domain randomisation, pushes, the action filter."""

import math

import numpy as np
import pytest
import torch

import bezlab
from helpers import zero_step


def dr_env(n=8, extra=(), **kw):
    return bezlab.make_env("walk", n, ["randomization=thesis", *extra], seed=0, **kw)


def test_randomised_parameters_lie_in_range_and_differ_between_robots_and_episodes():
    env = dr_env()
    td = env.reset()
    r = td["randomization"]
    assert ((r["mass"] >= 0.5) & (r["mass"] <= 1.5)).all() and r["mass"].std() > 0.05
    assert ((r["friction"] >= 0.7) & (r["friction"] <= 1.3)).all()
    assert set(r["latency"].unique().tolist()) <= {0.0, 1.0, 2.0}
    # the physics of each robot follows its draw
    masses = env.sim.batch.expanded("body_mass")
    assert np.allclose(masses[:, 1] / env.sim.model.body_mass[1], r["mass"][:, 0].numpy(), rtol=1e-5)
    friction = env.sim.batch.expanded("geom_friction")[:, 0, 0]
    assert np.allclose(friction / env.sim.model.geom_friction[0, 0], r["friction"][:, 0].numpy(), rtol=1e-5)
    gains = env.sim.batch.expanded("actuator_gainprm")[:, :, 0]
    assert np.allclose(gains / env.sim.model.actuator_gainprm[:, 0], r["kp"].numpy(), rtol=1e-5)
    before = r["mass"].clone()
    env.reset()  # a new episode draws again
    assert not torch.equal(before, env.randomizer.values["mass"])


def test_fixed_when_randomisation_is_off():
    env = bezlab.make_env("walk", 4, seed=0)
    assert not env.randomizer.cfg and env.sim.batch.expanded("body_mass") is None
    assert "randomization" not in env.reset().keys() or len(env.reset()["randomization"].keys()) == 0


def test_a_push_changes_the_robot_velocity():
    env = bezlab.make_env("walk", 2, ["randomization=none", "randomization.enabled=true",
                                      "+randomization.push={dist:uniform,low:0.5,high:0.5,interval_s:0.25}"], seed=0)
    td = env.reset()
    speeds = []
    for _ in range(31):
        out, td = zero_step(env, td)
        speeds.append(float(env.state.lin_vel_world[:, :2].norm(dim=-1).min()))
    assert max(speeds[:25]) < 0.1  # standing still before the push at 0.25 s (step 30)
    assert speeds[-1] > 0.4  # the kick of 0.5 m/s per axis


def test_latency_delays_the_targets():
    env = bezlab.make_env("walk", 2, ["randomization=none", "randomization.enabled=true",
                                      "+randomization.latency={dist:uniform,low:2,high:2}"], seed=0)
    td = env.reset()
    td["action"] = torch.ones(2, 18)
    env.step(td)
    ready = env.ready_pose.numpy()
    assert np.allclose(env.sim.ctrl, ready, atol=1e-6)  # two steps late: still the ready pose
    env.step(td)
    assert np.allclose(env.sim.ctrl, ready, atol=1e-6)
    env.step(td)
    assert not np.allclose(env.sim.ctrl[:, 4:], ready[4:])


def test_bad_randomisation_config_is_refused():
    with pytest.raises(ValueError, match="randomization has unknown entries"):
        bezlab.make_env("walk", 2, ["randomization=thesis", "+randomization.wind={std:1}"])
    with pytest.raises(ValueError, match="randomization.mass.dist must be one of"):
        bezlab.make_env("walk", 2, ["randomization=thesis", "randomization.mass.dist=cauchy"])


def test_low_pass_filter_attenuates_a_step_as_designed():
    cutoff = 5.0
    env = bezlab.make_env("walk", 1, ["+task.action_filter_hz=5.0"], seed=0)
    td = env.reset()
    alpha = 1 - math.exp(-2 * math.pi * cutoff / 120)
    targets = []
    for _ in range(24):
        td["action"] = torch.ones(1, 18)
        td = env.step_mdp(env.step(td))
        targets.append(env.sim.ctrl[0, 6] - env.ready_pose[6].item())  # left hip pitch
    scale = env.action_scale
    expected = [scale * (1 - (1 - alpha) ** (k + 1)) for k in range(24)]
    assert np.allclose(targets, expected, atol=1e-5)
    assert targets[0] < 0.25 * scale  # the first step passes a quarter of the step at most
    with pytest.raises(ValueError, match="action_filter_hz must be positive"):
        bezlab.make_env("walk", 1, ["+task.action_filter_hz=-1"])


def test_contact_time_randomisation_softens_each_robot_s_contacts_by_its_draw():
    env = bezlab.make_env("walk", 6, ["randomization=robust"], seed=0)
    td = env.reset()
    r = td["randomization"]["contact_time"][:, 0].numpy()
    assert ((r >= 0.5) & (r <= 3.0)).all() and r.std() > 0.1
    solref = env.sim.batch.expanded("geom_solref")
    assert np.allclose(solref[:, :, 0] / env.sim.model.geom_solref[None, :, 0], r[:, None], rtol=1e-5)
    # softer contacts let the standing robot sink deeper into the floor
    zero_step(env, td, 60)
    z = env.sim.qpos[:, 2]
    soft, hard = int(np.argmax(r)), int(np.argmin(r))
    assert z[soft] < z[hard] - 1e-4


def test_the_critic_can_read_each_robots_randomised_physics_and_the_policy_cannot():
    env = bezlab.make_env("walk", 4, ["randomization=ground_and_servos", "+task.critic_observations.physics={}"],
                          seed=0)
    plain = bezlab.make_env("walk", 4, ["randomization=ground_and_servos"], seed=0)
    assert env.privileged_dim == 4 and env.obs_dim == plain.obs_dim  # friction, contact time, torque, speed
    out = env.step(env.reset().set("action", torch.zeros(4, 18)))["next"]
    r = out["randomization"]
    drawn = torch.cat([r[k] for k in ("friction", "contact_time", "torque", "speed")], dim=-1)
    torch.testing.assert_close(out["critic_observation"], drawn)
    assert drawn[:, 1].std() > 0.1  # the robots' grounds differ, so the column tells them apart
    with pytest.raises(ValueError, match="physics reads the randomised factors, and randomization is off"):
        bezlab.make_env("walk", 2, ["+task.critic_observations.physics={}"])


def test_servos_randomisation_covers_the_tired_servo_profile_and_leaves_the_ground_alone():
    env = bezlab.make_env("walk", 64, ["randomization=servos"], seed=0)
    r = env.reset()["randomization"]
    assert set(r.keys()) == {"kp", "torque", "speed"}
    assert env.sim.batch.expanded("geom_friction") is None and env.sim.batch.expanded("geom_solref") is None
    strict = {"kp": 15.0 / 20.0, "torque": 0.8, "speed": 0.8}  # physics=strict_servo's legs
    for name, value in strict.items():
        cfg = env.randomizer.cfg[name]
        assert cfg["low"] < value < cfg["high"], name  # the tired servos are in-distribution
        assert cfg["low"] <= r[name].min() < value < r[name].max() <= cfg["high"], name
    forces = env.sim.batch.expanded("actuator_forcerange")[:, :, 1]
    assert np.allclose(forces / env.sim.model.actuator_forcerange[:, 1], r["torque"].numpy(), rtol=1e-5)


def test_fatigue_scales_gain_torque_and_speed_together():
    env = bezlab.make_env("walk", 16, ["randomization=tired_servos"], seed=0)
    f = env.reset()["randomization"]["fatigue"][:, 0]
    assert 0.7 <= f.min() < 0.8 and f.max() <= 1.05 and f.std() > 0.05
    m, legs = env.sim.model, env.sim.idx.actuators
    gains = env.sim.batch.expanded("actuator_gainprm")[:, legs, 0] / m.actuator_gainprm[legs, 0]
    forces = env.sim.batch.expanded("actuator_forcerange")[:, legs, 1] / m.actuator_forcerange[legs, 1]
    dof = env.sim.idx.joint_dof
    damping = env.sim.batch.expanded("dof_damping")[:, dof] / m.dof_damping[dof]
    for scale in (gains, forces):
        assert np.allclose(scale, f.numpy()[:, None], rtol=1e-5)
    assert np.allclose(damping, 1.0, rtol=1e-5)  # back-EMF = stall / speed: both scaled alike


def test_frictionloss_scales_the_joints_dry_friction_per_robot():
    env = bezlab.make_env("walk", 16, ["randomization=worn_servos"], seed=0)
    f = env.reset()["randomization"]["frictionloss"][:, 0]
    assert 1.0 <= f.min() and f.max() <= 2.2 and f.std() > 0.1
    dof, m = env.sim.idx.joint_dof, env.sim.model
    per_robot = env.sim.batch.expanded("dof_frictionloss")
    assert np.allclose(per_robot[:, dof] / m.dof_frictionloss[dof], f.numpy()[:, None], rtol=1e-5)
    free = np.setdiff1d(np.arange(m.nv), dof)  # the floating base keeps none
    assert np.all(per_robot[:, free] == m.dof_frictionloss[free])


def test_tired_worn_servos_reach_the_strict_servo_corner_that_worn_servos_almost_never_draws():
    def corner_share(name: str) -> float:
        env = bezlab.make_env("walk", 512, [f"randomization={name}"], seed=0)
        r = env.reset()["randomization"]
        one = torch.ones(512, 1)
        tired = r.get("fatigue", one)
        kp, torque, speed = (r.get(k, one) * tired for k in ("kp", "torque", "speed"))
        weak = (kp <= 0.8) & (torque <= 0.85) & (speed <= 0.85) & (r["frictionloss"] >= 1.9)
        return float(weak.float().mean())

    # near the corner (gain 0.8, torque and speed 0.85, friction 1.9x or beyond): ~7 % and ~0.8 %
    assert corner_share("tired_worn_servos") > 0.04 > 0.02 > corner_share("worn_servos")


def test_soft_ground_draws_only_the_contact_time_and_a_2_5x_draw_is_the_soft_contacts_profile():
    from bezlab.evaluation.transfer import physics_overrides

    r = bezlab.make_env("walk", 64, ["randomization=soft_ground"], seed=0).reset()["randomization"]
    assert set(r.keys()) == {"contact_time"}
    drawn = r["contact_time"][:, 0].numpy()
    assert ((drawn >= 1.0) & (drawn <= 3.0)).all() and drawn.max() > 2.5  # soft_contacts (2.5x) inside
    # a robot drawn at 2.5x runs the trajectory of physics=soft_contacts, not of the nominal floor
    at = ["task.params.goal_mode=fixed"]
    envs = [bezlab.make_env("walk", 2, at + extra, seed=3) for extra in (
        ["randomization=soft_ground", "randomization.contact_time.low=2.5", "randomization.contact_time.high=2.5"],
        physics_overrides("soft_contacts"), [])]
    heights = []
    for env in envs:
        td = env.reset()
        for t in range(120):
            td["action"] = 0.3 * torch.sin(torch.full((2, 18), t / 10.0))
            td = env.step(td)["next"]
        heights.append(env.state.torso_pos[:, 2].clone())
    drawn, profile, nominal = heights
    torch.testing.assert_close(drawn, profile)
    assert (drawn - nominal).abs().max() > 1e-4


def test_a_nominal_share_of_the_robots_runs_the_nominal_physics_the_rest_their_draws():
    env = bezlab.make_env("walk", 256, ["randomization=tired_worn_ground", "+randomization.nominal_share=0.25"],
                          seed=0)
    r = env.reset()["randomization"]
    nominal = (r["fatigue"][:, 0] == 1.0) & (r["frictionloss"][:, 0] == 1.0) & (r["contact_time"][:, 0] == 1.0)
    assert 0.15 < float(nominal.float().mean()) < 0.35  # a quarter of 256, and all values at once
    drawn = ~nominal
    assert (r["friction"][drawn, 0] != 1.0).all() and (r["friction"][nominal, 0] == 1.0).all()
    # the model fields of a nominal robot are the nominal model's
    model = env.sim.model
    friction = env.sim.batch.expanded("geom_friction")[:, 0, 0]
    gains = env.sim.batch.expanded("actuator_gainprm")[:, :, 0]
    assert np.allclose(friction[nominal.numpy()], model.geom_friction[0, 0])
    assert np.allclose(gains[nominal.numpy()], model.actuator_gainprm[:, 0])
    assert not np.allclose(gains[drawn.numpy()], model.actuator_gainprm[:, 0])
    plain = bezlab.make_env("walk", 256, ["randomization=tired_worn_ground"], seed=0).reset()["randomization"]
    assert not (plain["friction"][:, 0] == 1.0).any()  # without it no robot draws exactly nominal
    with pytest.raises(ValueError, match=r"randomization.nominal_share must be in \[0, 1\], got 1.5"):
        bezlab.make_env("walk", 2, ["randomization=tired_worn_ground", "+randomization.nominal_share=1.5"])


def test_a_curriculum_widens_a_drawn_range_and_the_next_resets_draw_from_it():
    from bezlab.curricula import Curriculum

    env = bezlab.make_env("walk", 64, ["randomization=soft_ground"], seed=0)  # contact time 1-3x
    cur = Curriculum({"schedules": [{"param": "randomization.contact_time.high", "start": 1.2, "end": 3.0,
                                     "frames": [0, 1000]}]}, env)
    cur.update(0, {})
    early = env.reset()["randomization"]["contact_time"][:, 0]
    assert ((early >= 1.0) & (early <= 1.2)).all()  # the narrow range at the start
    solref = env.sim.batch.expanded("geom_solref")[:, 0, 0]  # the floor's time constant follows each draw
    assert np.allclose(solref / env.sim.model.geom_solref[0, 0], early.numpy(), rtol=1e-5)
    cur.update(1000, {})
    late = env.reset()["randomization"]["contact_time"][:, 0]
    assert late.max() > 2.5 and (late <= 3.0).all()  # the whole range by the schedule's end
    env.set_param("randomization.nominal_share", 1.0)
    assert (env.reset()["randomization"]["contact_time"] == 1.0).all()
    for bad in ("randomization.friction.high", "randomization.contact_time.std", "randomization.nominal_share"):
        with pytest.raises(ValueError, match="randomization"):
            env.set_param(bad, 2.0)
    lagged = dr_env(2)  # randomization=thesis: latency 0-2 steps, a buffer of 2
    lagged.set_param("randomization.latency.high", 1.0)
    with pytest.raises(ValueError, match="latency.high"):
        lagged.set_param("randomization.latency.high", 3.0)
