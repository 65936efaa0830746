"""Bad input fails before any simulation starts, with an error naming the field."""

import pytest

import bezlab


@pytest.mark.parametrize("args, kwargs, match", [
    (("fly", 2), {}, r"unknown task 'fly'; available: \['jump', 'kick', 'walk', 'walk_thesis'"),
    (("walk", 0), {}, "num_envs must be a positive integer"),
    (("walk", -3), {}, "num_envs must be a positive integer"),
    (("walk", 2), {"task": {"observations": {"x_ray": {}}}}, r"task.observations.x_ray.*available"),
    (("walk", 2), {"task": {"rewards": {"dance": {"weight": 1.0}}}}, r"task.rewards.dance.*available"),
    (("walk", 2), {"task": {"rewards": {"height": {"weight": 1.0, "hieght": 2}}}}, r"unknown parameters \['hieght'\]"),
    (("walk", 2), {"task": {"terminations": {"boredom": {}}}}, r"task.terminations.boredom"),
    (("walk", 2), {"task": {"frozen_joints": ["left_knee"]}}, r"unknown joint 'left_knee'"),
    (("walk", 2), {"robot": {"feet": "skates"}}, r"robot.feet must be one of \['flat', 'cleats'\]"),
    (("walk", 2), {"task": {"params": {"goal_mode": "anywhere"}}}, r"goal_mode must be one of \['fixed', 'random', 'mixed'\]"),
    (("walk", 2), {"task": {"params": {"goal_mod": "random"}}}, r"goal_mod"),
    (("walk", 2), {"sim": {"solver": "magic"}}, r"sim.solver must be one of"),
    (("walk", 2), {"task": {"action_scale": 5.0}}, r"action_scale must be in \(0, pi\]"),
    (("walk", 2), {"robot": {"servo": {"legs": {"model": "mx106"}}}}, r"robot.servo.legs.model must be one of"),
])
def test_bad_input_is_a_clear_error(args, kwargs, match):
    with pytest.raises(ValueError, match=match):
        bezlab.make_env(*args, **kwargs)


def test_bad_key_in_overrides_names_it():
    with pytest.raises(ValueError, match="substepz"):
        bezlab.make_env("walk", 2, sim={"substepz": 4})
