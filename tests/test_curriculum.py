"""Curricula: stage triggers, schedules, runtime parameter changes, warm starts."""

import pytest
import torch

import bezlab
from bezlab.curricula import Curriculum
from bezlab.envs.factory import compose_config


def walk_env(n=4, **kw):
    return bezlab.make_env("walk", n, seed=0, **kw)


def test_stage_switches_when_its_metric_trigger_fires_with_patience():
    env = walk_env()
    cur = Curriculum(compose_config("train", ["curriculum=walk_random_goal"]).curriculum, env)
    assert cur.stage == "straight_goal" and env.task.goal_mode == "fixed"
    rate = "episode/term_rate/goal_reached"
    assert cur.update(1000, {rate: 0.9}) == [] and cur.update(2000, {rate: 0.5}) == []  # not held
    assert cur.update(3000, {rate: 0.85}) == [] and cur.update(4000, {rate: 0.9}) == []
    events = cur.update(5000, {rate: 0.95})  # third iteration in a row above 0.8
    assert len(events) == 1 and "random_goal" in events[0]
    assert cur.stage == "random_goal" and env.task.goal_mode == "random"
    env.reset()
    assert not torch.allclose(env.goal_xy - env.start_xy, torch.tensor([[2.0, 0.0]]).expand(4, 2))


def test_a_reward_weight_set_while_running_weights_the_next_steps_reward():
    from bezlab.envs.live_params import set_param

    env = walk_env(2)
    td = env.reset()
    set_param(env, "task.rewards.upright.weight", 0.7)
    td["action"] = torch.zeros(2, 18)
    nxt = env.step(td)["next"]
    upright = env.reward_terms[[t.name for t in env.reward_terms].index("upright")]
    raw = upright(env.state)
    assert raw.abs().min() > 0  # a standing robot is upright: the weight shows
    torch.testing.assert_close(nxt["reward_terms", "upright"].reshape(-1), 0.7 * raw)


def test_frame_trigger_and_linear_schedule():
    env = walk_env()
    cfg = {"stages": [{"name": "a", "set": {"task.rewards.upright.weight": 0.2}},
                      {"name": "b", "when": {"frames": 100}, "set": {"task.rewards.upright.weight": 1.0}}],
           "schedules": [{"param": "task.params.distance", "start": 1.0, "end": 3.0, "frames": [0, 200]}]}
    cur = Curriculum(cfg, env)
    cur.update(50, {})
    assert env.task.cfg["distance"] == pytest.approx(1.5) and cur.index == 0
    names = [t.name for t in env.reward_terms]
    assert env.reward_weights[names.index("upright")] == 0.2
    cur.update(100, {})
    assert cur.index == 1 and env.reward_weights[names.index("upright")] == 1.0
    cur.update(1000, {})
    assert env.task.cfg["distance"] == pytest.approx(3.0)  # held at the end value
    assert cur.values() == {"curriculum/stage": 1.0, "curriculum/task.params.distance": 3.0}


def test_set_param_changes_term_params_and_rejects_bad_paths():
    env = walk_env()
    env.set_param("task.terminations.fall.height", 0.5)  # every robot is now "fallen"
    td = env.reset()
    td["action"] = torch.zeros(4, 18)
    assert env.step(td)["next", "terminated"].all()
    with pytest.raises(ValueError, match="only terms active from the start"):
        env.set_param("task.rewards.torque.weight", 1.0)  # zero weight: not computed
    with pytest.raises(ValueError, match="goal_mode must be one of"):
        env.set_param("task.params.goal_mode", "sideways")
    with pytest.raises(ValueError, match="cannot set"):
        env.set_param("sim.substeps", 4)


def test_bad_curriculum_configs_are_refused():
    env = walk_env()
    with pytest.raises(ValueError, match="needs a trigger"):
        Curriculum({"stages": [{"name": "a"}, {"name": "b", "set": {}}]}, env)
    with pytest.raises(ValueError, match="unknown keys"):
        Curriculum({"stages": [{"name": "a"}, {"name": "b", "when": {"frame": 3}}]}, env)


def test_state_dict_restores_the_stage():
    env = walk_env()
    cfg = compose_config("train", ["curriculum=walk_random_goal"]).curriculum
    cur = Curriculum(cfg, env)
    for i in range(3):
        cur.update(i, {"episode/term_rate/goal_reached": 1.0})
    env2 = walk_env()
    cur2 = Curriculum(cfg, env2)
    cur2.load_state_dict(cur.state_dict())
    assert cur2.stage == "random_goal" and env2.task.goal_mode == "random"


TINY = ["num_envs=8", "frames=256", "algo.horizon=16", "algo.minibatch=64", "algo.hidden=[16,16]",
        "task.episode_length_s=0.5", "eval.episodes=0", "record.steps=0", "checkpoint_every=1"]


def test_warm_start_loads_the_earlier_policy(tmp_path):
    from bezlab.train import train
    from bezlab.training import checkpoint

    train(compose_config("train", TINY + ["seed=1"]), tmp_path / "a")
    first = checkpoint.load(tmp_path / "a")
    # a second stage from it with lr 0: its policy stays exactly the loaded one
    train(compose_config("train", TINY + ["seed=2", f"init_from={tmp_path / 'a'}", "algo.lr=0",
                                          "algo.kl_target=null", "task.rewards.upright.weight=1.0"]),
          tmp_path / "b")
    second = checkpoint.load(tmp_path / "b")
    for key, value in first["actor"].items():
        assert torch.equal(value, second["actor"][key]) or key.endswith(("mean", "var", "count")), key
    assert second["config"]["task"]["rewards"]["upright"]["weight"] == 1.0  # the changed term
    fresh = {k: v for k, v in first["actor"].items()}
    train(compose_config("train", TINY + ["seed=2", "algo.lr=0", "algo.kl_target=null"]), tmp_path / "c")
    cold = checkpoint.load(tmp_path / "c")["actor"]
    assert any(not torch.equal(fresh[k], cold[k]) for k in fresh if "weight" in k)


def test_a_schedule_bound_to_a_stage_stops_when_the_stage_ends():
    env = walk_env()
    cur = Curriculum({"stages": [{"name": "tighten"},
                                 {"name": "relax", "when": {"frames": 200}, "set": {"task.params.distance": 2.5}}],
                      "schedules": [{"param": "task.params.distance", "start": 1.0, "end": 0.5,
                                     "frames": [0, 100], "stage": "tighten"}]}, env)
    cur.update(100, {})
    assert env.task.cfg["distance"] == pytest.approx(0.5)
    cur.update(200, {})
    cur.update(300, {})
    assert cur.stage == "relax" and env.task.cfg["distance"] == pytest.approx(2.5)  # relaxed, held
    with pytest.raises(ValueError, match="names stage 'nope'"):
        Curriculum({"stages": [{"name": "a"}], "schedules": [{"param": "task.params.distance", "start": 1,
                                                               "end": 2, "frames": [0, 1], "stage": "nope"}]}, env)


def test_a_curriculum_switches_on_a_term_that_starts_at_weight_zero():
    from bezlab.curricula.curriculum import rewards_it_sets

    cfg = {"stages": [{"name": "plain"},
                      {"name": "tidy", "when": {"frames": 100}, "set": {"task.rewards.height.weight": -2.0}}]}
    assert rewards_it_sets(cfg) == ["height"]
    with pytest.raises(ValueError, match="task.keep_rewards"):  # left out at weight 0 otherwise
        Curriculum(cfg, bezlab.make_env("walk", 2)).update(200, {})
    env = bezlab.make_env("walk", 2, [f"task.keep_rewards={rewards_it_sets(cfg)}"])
    cur = Curriculum(cfg, env)
    td = env.reset()
    out = env.step(td.set("action", torch.zeros(2, 18)))
    assert float(out["next", "reward_terms", "height"].abs().sum()) == 0.0  # weight 0 so far
    cur.update(200, {})
    out = env.step(env.step_mdp(out).set("action", torch.zeros(2, 18)))
    assert float(out["next", "reward_terms", "height"].abs().sum()) > 0.0  # switched on: |z - 0.325| * -2
