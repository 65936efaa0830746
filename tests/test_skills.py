"""The skills' terms of comparison: the thesis's physics profile, honest attempts in the
evaluation (whole kicks, the configured fall height, smoothness, the profile named), and the
pretrained policies that ship in the package."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
import torch

import bezlab
from bezlab import policies
from bezlab.cli import eval_main, run_scripted_eval, scripted_overrides
from bezlab.envs.factory import compose_config, config_dir, env_config, env_from_config
from bezlab.evaluation.episodes import BALL_MOVED, run_episodes
from bezlab.evaluation.metrics import kick_metrics, walk_metrics
from bezlab.evaluation.policy import load_policy, profile_of
from bezlab.motion.keyframes import KeyframePlayer, load_motion
from bezlab.robot.mjcf import links
from bezlab.training import checkpoint
from helpers import flat

THESIS = ["robot=thesis_pd", "sim=thesis", "~task.terminations.fall"]


def stand(overrides: list[str], seconds: float = 5.0, n: int = 8) -> tuple[float, float]:
    """(lowest torso height, fastest joint speed) of n robots holding the ready pose (action 0)."""
    env = bezlab.make_env("walk", n, overrides, seed=3)
    td = env.reset()
    low, fast = math.inf, 0.0
    for _ in range(int(round(seconds / env.sim.control_dt))):
        td["action"] = torch.zeros(n, 18)
        td = env.step_mdp(env.step(td))
        low = min(low, float(env.state.torso_pos[:, 2].min()))
        fast = max(fast, float(env.state.joint_vel.abs().max()))
    return low, fast


# ---------------------------------------------------------------- robot=thesis_pd sim=thesis
def test_thesis_profile_is_the_isaac_gym_drive_at_60_hz():
    cfg = compose_config("env", ["robot=thesis_pd", "sim=thesis"])
    env = bezlab.make_env("walk", 1, ["robot=thesis_pd", "sim=thesis"])
    m, act = env.sim.model, env.sim.actuators
    assert env.sim.control_dt == pytest.approx(1 / 60) and m.opt.timestep == pytest.approx(1 / 480)
    assert (m.actuator_gainprm[act, 0] == 100).all() and (m.actuator_forcerange[act, 1] == 2.5).all()
    assert (m.actuator_biasprm[act, 2] == -7.5).all()  # kd inside the 2.5 N m clamp, as Isaac's drive
    dof = env.sim.joint_dof
    assert m.dof_damping[dof] == pytest.approx([0.0] * 18)  # no back-EMF: no torque-speed line
    assert m.dof_armature[dof] == pytest.approx([0.001] * 18)
    assert m.dof_frictionloss[dof] == pytest.approx([0.1] * 18)
    assert cfg.robot.fix_com_slips is False


def test_thesis_profile_stands_five_seconds_at_zero_action():
    low, fast = stand(THESIS)
    assert low > 0.30 and fast < 2.0


def test_the_clamped_kd_chatters_at_the_thesis_physics_step_which_is_why_sim_thesis_is_finer():
    # Isaac stepped PhysX at 1/120 s; MuJoCo's clamped kd at 1/120 s chatters and Bez falls
    low, fast = stand([*THESIS, "sim.substeps=2"])
    assert low < 0.2 and fast > 10


def test_com_slips_are_a_switch():
    fixed = {l.name: l.com for l in links(fix_com_slips=True)}
    urdf = {l.name: l.com for l in links(fix_com_slips=False)}
    assert fixed["left_calve"][2] == pytest.approx(-0.0150123) and urdf["left_calve"][2] == pytest.approx(-0.0150123e-3)
    assert urdf["right_ankle"][0] == pytest.approx(-0.020939e-3)
    assert {k for k in fixed if fixed[k] != urdf[k]} == {f"{s}_{n}" for s in ("left", "right") for n in ("calve", "ankle")}


def test_profile_of_names_the_physics():
    assert profile_of(compose_config("env", [])) == "robot=bez sim=default"
    assert profile_of(compose_config("env", ["robot=thesis_pd", "sim=thesis"])) == "robot=thesis_pd sim=thesis"
    assert profile_of(compose_config("env", ["sim.floor_friction=0.5"])) == "robot=bez sim=default+changes"


# ---------------------------------------------------------------- honest attempts
def test_a_kick_attempt_lasts_two_seconds_past_the_first_ball_movement():
    # the team's scripted kick reaches the goal area (which ends a training episode); the attempt
    # goes on for 2 s after the ball first moved, so a fall after contact would count
    _, r = run_scripted_eval("rightkick", "kick", episodes=2)
    assert r["accuracy_of_2"] == 2 and r["fell_of_2"] == 0 and r["kick_time_s"] > 7
    assert r["episode_s"] == pytest.approx(r["kick_time_s"] + 2.0, abs=2 / 120)
    assert r["profile"] == "robot=bez sim=default" and r["attempts"] == 2
    assert r["fell_in_5s_of_2"] == 0  # and it still stands 5 s after


class ToppleAfterKick(KeyframePlayer):
    """The team's scripted kick, then every joint target at its bound from `after` s past the
    ball's first movement (Bez topples within 0.3 s of that)."""

    after = 2.5

    def bind(self, env):
        self.kicked = torch.full((env.num_envs,), -1)  # the step the ball first moved, per robot
        return super().bind(env)

    def __call__(self, td):
        td = super().__call__(td)
        s, step = self.env.state, self.env.episode_step
        moved = (s.ball_pos[:, :2] - s.ball_start_xy).norm(dim=-1) > BALL_MOVED  # as the attempt's clock
        self.kicked = torch.where(moved & (self.kicked < 0), step, self.kicked)
        late = (self.kicked >= 0) & ((step - self.kicked) * self.env.sim.control_dt > self.after)
        td["action"] = torch.where(late[:, None], 1.0, td["action"])
        return td


def test_a_kick_that_falls_after_its_follow_through_is_counted_by_fell_in_5s():
    # the 2 s attempt ends before the fall; the same attempts run on 5 s past the kick see it
    base = scripted_overrides("rightkick", "kick")
    player = ToppleAfterKick(load_motion("rightkick"))

    def make_env(extra):
        return player.bind(env_from_config(env_config("kick", 2, [*base, *extra]), seed=0)).env

    r = kick_metrics(make_env, player)
    assert r["accuracy_of_2"] == 2 and r["fell_of_2"] == 0 and r["fell_in_5s_of_2"] == 2


def test_a_walk_that_falls_past_its_goal_is_counted_by_fell_long():
    # the straight goal sits 5 cm ahead, reached at once; walking on toward a goal 100 m ahead the
    # whole 3 s episode, the robot is toppled 1 s in (every joint target at its bound)
    envs = []

    def make_env(extra):
        envs.append(bezlab.make_env("walk", 2, ["task.params.distance=0.05", "task.episode_length_s=3", *extra]))
        return envs[-1]

    def topple_after_1s(td):
        late = envs[-1].episode_step.float() * envs[-1].sim.control_dt > 1.0
        return td.set("action", late[:, None].float().expand(2, 18).clone())

    r = walk_metrics(make_env, topple_after_1s)
    assert r["reached_goal_of_2"] == 2 and r["fell_of_2"] == 0 and r["episode_s"] < 0.1
    assert r["goal_straight_m"] == pytest.approx(0.05)  # the table says how far the straight attempt went
    assert r["fell_long_of_2"] == 2 and 1.0 < r["episode_long_s"] < 2.0


@pytest.mark.parametrize("height, fell", [(0.6, True), (0.2, False)])
def test_fell_uses_the_configured_fall_height(height, fell):
    env = bezlab.make_env("walk", 3, [f"task.terminations.fall.height={height}", "task.episode_length_s=0.2"])
    assert run_episodes(env)["fell"].tolist() == [fell] * 3


def bang_bang(n: int):
    """A policy whose every action flips between +1 and -1 each step, +1 first."""
    sign = {"s": -1.0}

    def policy(td):
        sign["s"] = -sign["s"]
        return td.set("action", torch.full((n, 18), sign["s"]))

    return policy


def test_smoothness_of_a_bang_bang_policy():
    env = bezlab.make_env("walk", 2, ["task.episode_length_s=0.1"])  # 12 control steps
    r = run_episodes(env, bang_bang(2))
    t = env.max_steps
    assert r["action_delta"].tolist() == pytest.approx([(1 + 2 * (t - 1)) / t] * 2)
    assert r["saturated"].tolist() == [1.0, 1.0]
    still = run_episodes(env)
    assert still["action_delta"].tolist() == [0.0, 0.0] and still["saturated"].tolist() == [0.0, 0.0]


def test_smoothness_is_measured_on_the_filtered_action_the_servos_get():
    env = bezlab.make_env("walk", 2, ["task.episode_length_s=0.1", "+task.action_filter_hz=4.0"])
    alpha = 1 - math.exp(-2 * math.pi * 4.0 * env.control_dt)
    filtered, deltas, s = 0.0, [], -1.0
    for _ in range(env.max_steps):  # the low-pass by hand: f += alpha (a - f), from f = 0
        s = -s
        new = filtered + alpha * (s - filtered)
        deltas.append(abs(new - filtered))
        filtered = new
    r = run_episodes(env, bang_bang(2))
    assert r["action_delta"].tolist() == pytest.approx([sum(deltas) / len(deltas)] * 2, rel=1e-5)
    assert r["action_delta"][0] < 0.5 and r["saturated"].tolist() == [0.0, 0.0]  # unfiltered: 1.9, all saturated


# ---------------------------------------------------------------- pretrained skills
def test_an_unknown_policy_names_the_shipped_ones():
    with pytest.raises(SystemExit, match="shipped policies"):
        eval_main(["policy=no_such_skill"])


TINY_RUN = ["num_envs=4", "algo.horizon=8", "algo.minibatch=32", "algo.hidden=[8,8]", "frames=64",
            "eval.episodes=0", "record.steps=0"]


def test_ship_keeps_the_policy_and_a_half_precision_critic_to_fine_tune_under(tmp_path):
    from bezlab.train import train

    run = tmp_path / "run"
    train(compose_config("train", TINY_RUN), run)
    path = policies.ship(run, "tiny", tmp_path)
    shipped = torch.load(path, weights_only=True)
    assert "optim" not in shipped and "actor" in shipped
    trained = checkpoint.load(run)["critic"]
    layers = [k for k in trained if k.endswith((".weight", ".bias"))]
    assert layers and all(shipped["critic"][k].dtype == torch.float16 for k in layers)
    stats = [k for k in trained if k not in layers]  # the normaliser's statistics stay exact
    assert stats and all(torch.equal(shipped["critic"][k], trained[k]) for k in stats)
    env, actor, _ = load_policy(str(path), 2)
    out = env.step(actor(env.reset()))
    assert torch.isfinite(out["next", "observation"]).all()
    # a fine-tune from it starts under that critic: with the actor frozen by a warm-up and lr 0,
    # the critic it saves is the shipped one (to half precision), not a fresh one
    train(compose_config("train", [*TINY_RUN, f"init_from={path}", "algo.lr=0", "algo.critic_warmup=100"]),
          tmp_path / "fine")
    fine = checkpoint.load(tmp_path / "fine")["critic"]
    assert all(torch.allclose(fine[k], trained[k], atol=1e-3, rtol=1e-3) for k in layers)


def test_a_critic_fitted_to_a_shipped_policy_is_attached_and_a_changed_actor_refused(tmp_path):
    from bezlab.train import train

    train(compose_config("train", TINY_RUN), tmp_path / "run")
    shipped = policies.ship(tmp_path / "run", "tiny", tmp_path / "v1")
    # the actor frozen (the warm-up outlasts the run): only the critic learns
    train(compose_config("train", [*TINY_RUN, f"init_from={shipped}", "algo.critic_warmup=1000", "seed=1"]),
          tmp_path / "fit")
    out = policies.attach_critic(tmp_path / "fit", "tiny", tmp_path / "v2", policy_file=shipped)
    before, after, fit = (torch.load(p, weights_only=True) for p in (shipped, out, tmp_path / "fit" / "checkpoint.pt"))
    assert all(torch.equal(after["actor"][k], before["actor"][k]) for k in before["actor"])
    assert after["config"] == before["config"] and after["frames"] == before["frames"]
    assert all(torch.equal(after["critic"][k], v) for k, v in policies.half_layers(fit["critic"]).items())
    assert not all(torch.equal(after["critic"][k], before["critic"][k]) for k in before["critic"])
    train(compose_config("train", [*TINY_RUN, f"init_from={shipped}", "seed=1"]), tmp_path / "moved")
    with pytest.raises(ValueError, match="changed policy 'tiny'.s actor"):  # a run that trained the actor
        policies.attach_critic(tmp_path / "moved", "tiny", tmp_path / "v3", policy_file=shipped)


@pytest.mark.parametrize("name", policies.available())
def test_each_shipped_policy_loads_takes_a_step_and_is_small(name):
    path = policies.path(name)
    assert path.stat().st_size <= 1 << 20
    env, actor, cfg = load_policy(str(path), 2)
    out = env.step(actor(env.reset()))
    assert torch.isfinite(out["next", "observation"]).all() and torch.isfinite(out["action"]).all()


RUN_KEYS = ("seed", "sim.nthread", "update_threads", "init_from")  # how a run was launched, not its recipe


@pytest.mark.parametrize("name", policies.available())
def test_each_shipped_policy_s_recipe_trains_the_config_it_was_trained_with(name):
    """The recipe a shipped policy names composes to the config saved with it, on every key saved
    but how the run was launched, and with its action-mean bound: a policy saved without
    `algo.loc_bound` trained unbounded, so its recipe must not train bounded."""
    from omegaconf import OmegaConf

    saved = checkpoint.load(str(policies.path(name)))["config"]
    recipe = compose_config("train", [f"+experiment={saved['experiment']['name']}"])
    want = flat({k: v for k, v in saved.items() if k not in ("experiment", "hydra")})
    got = flat(OmegaConf.to_container(recipe, resolve=True))
    differ = sorted(k for k in want if not k.startswith(RUN_KEYS) and got.get(k, "<absent>") != want[k])
    assert not differ, f"{name}: its recipe now trains {[(k, want[k], got.get(k, '<absent>')) for k in differ]}"
    assert got["algo.loc_bound"] == want.get("algo.loc_bound")


def test_a_termination_set_to_null_is_off():
    env = bezlab.make_env("kick", 2, ["task.terminations.ball_in_goal=null"])
    assert "ball_in_goal" not in [t.name for t in env.term_terms] and "fall" in [t.name for t in env.term_terms]


def test_a_time_out_termination_truncates_instead_of_terminating():
    """goal_reached with time_out: true ends the episode as the time limit does (GAE bootstraps
    past it); without it the goal is a terminal state."""
    def done_at_the_goal(overrides):
        env = bezlab.make_env("walk", 2, overrides)
        td = env.reset()
        env.goal_xy[0] = env.state.torso_pos[0, :2]  # robot 0 stands on its goal, robot 1 does not
        td["action"] = torch.zeros(2, 18)
        nxt = env.step(td)["next"]
        return nxt["terminated"].squeeze(-1).tolist(), nxt["truncated"].squeeze(-1).tolist()

    assert done_at_the_goal([]) == ([True, False], [False, False])
    assert done_at_the_goal(["+task.terminations.goal_reached.time_out=true"]) == ([False, False], [True, False])
    with pytest.raises(ValueError, match="task.terminations.goal_reached.time_out must be true or false"):
        bezlab.make_env("walk", 2, ["+task.terminations.goal_reached.time_out=1"])


def test_mixed_goals_are_straight_or_in_the_box():
    env = bezlab.make_env("walk", 400, ["task.params.goal_mode=mixed", "task.params.fixed_share=0.25"], seed=1)
    straight = (env.goal_xy - torch.tensor([2.0, 0.0])).norm(dim=-1) < 1e-6
    assert 0.18 < straight.float().mean() < 0.32
    assert (env.goal_xy[~straight].abs() <= 1.0 + 1e-6).all()


@pytest.mark.parametrize("recipe", sorted(p.stem for p in (Path(config_dir()) / "experiment" / "skills").glob("*.yaml")))
def test_each_skill_recipe_composes_checks_and_builds_its_env(recipe):
    from omegaconf import OmegaConf

    from bezlab.schema import check_train

    cfg = compose_config("train", [f"+experiment/skills={recipe}"])
    check_train(cfg)
    assert cfg.experiment.name == f"skills/{recipe}" and cfg.experiment.change
    env = env_from_config(OmegaConf.merge(cfg, {"num_envs": 2}))
    assert env.num_envs == 2


def test_mixed_straight_goals_spread_to_distance_max_and_fixed_stays_at_distance():
    over = ["task.params.goal_mode=mixed", "task.params.fixed_share=1.0", "task.params.distance_max=8.0"]
    env = bezlab.make_env("walk", 400, over, seed=1)
    ahead = env.goal_xy - env.start_xy
    assert torch.allclose(ahead[:, 1], torch.zeros(400), atol=1e-5)  # all straight ahead
    assert 2.0 - 1e-5 <= ahead[:, 0].min() and ahead[:, 0].max() <= 8.0 + 1e-5
    assert 4.5 < ahead[:, 0].mean() < 5.5 and ahead[:, 0].std() > 1.4  # uniform on 2-8 m: mean 5, std 1.73
    fixed = bezlab.make_env("walk", 4, ["task.params.distance_max=8.0"], seed=1)  # the evaluation's attempt
    assert torch.allclose(fixed.goal_xy - fixed.start_xy, torch.tensor([[2.0, 0.0]]).expand(4, 2))
    on = bezlab.make_env("walk", 2, ["task.params.distance_max=8.0", "task.params.distance=100"])  # walking on
    assert torch.allclose(on.goal_xy - on.start_xy, torch.tensor([[100.0, 0.0]]).expand(2, 2))
    with pytest.raises(ValueError, match="task.params.distance_max must be null or at least task.params.distance"):
        bezlab.make_env("walk", 2, ["task.params.goal_mode=mixed", "task.params.distance_max=1.0"])
