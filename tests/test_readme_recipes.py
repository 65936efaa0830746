"""The README's "add a reward term / a task / an observation group" recipes, followed literally."""

import math

import torch

import bezlab
from bezlab.envs.factory import env_config, env_from_config
from bezlab.envs.state import BezState
from bezlab.envs.tasks import TASKS, Task
from bezlab.envs.terms import REWARDS
from bezlab.envs.terms.rewards import reward


def test_a_reward_term_is_one_function_and_one_config_line():
    @reward
    def soles_above(s: BezState, height: float = 0.03) -> torch.Tensor:
        """How many of the 8 sole corners are higher than `height` (m)."""
        return (s.sole_height > height).float().sum(-1)

    try:
        env = bezlab.make_env("walk", 2, ["+task.rewards.soles_above={weight: 0.1, height: 0.0}"])
        out = env.step(env.reset().set("action", torch.zeros(2, 18)))["next"]
        value = out["reward_terms", "soles_above"]
        assert torch.allclose(value, 0.1 * (env.state.sole_height > 0.0).float().sum(-1, keepdim=True))
    finally:
        REWARDS.pop("soles_above")


def test_a_task_is_one_class_and_one_config():
    class CircleTask(Task):
        """Goals on a circle of `radius` m around the start, at a random bearing."""

        params = ("radius",)

        def reset(self, env, ids, gen):
            angle = torch.rand(len(ids), generator=gen) * 2 * math.pi
            r = float(self.cfg.get("radius", 1.0))
            self.goal_xy[ids] = env.start_xy[ids] + r * torch.stack([angle.cos(), angle.sin()], -1)

    TASKS["circle"] = CircleTask
    try:
        cfg = env_config("walk", 8)  # stands in for conf/task/circle.yaml: name and params
        cfg.task.name, cfg.task.params = "circle", {"radius": 1.5}
        env = env_from_config(cfg)
        torch.testing.assert_close((env.goal_xy - env.start_xy).norm(dim=-1), torch.full((8,), 1.5))
    finally:
        TASKS.pop("circle")


def test_an_observation_group_for_the_critic_is_one_config_line():
    env = bezlab.make_env("walk", 2, ["+task.critic_observations.lin_vel={}"])
    out = env.step(env.reset().set("action", torch.zeros(2, 18)))["next"]
    assert out["critic_observation"].shape == (2, 3) and out["observation"].shape == (2, env.obs_dim)
