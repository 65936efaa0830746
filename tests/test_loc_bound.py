"""algo.loc_bound: why a saturated action needs it, and that the policy, its training and its export obey it."""

from __future__ import annotations

import pytest
import torch
from tensordict import TensorDict
from torchrl.data import Bounded
from torchrl.envs.utils import ExplorationType, set_exploration_type
from torchrl.modules import TanhNormal

from bezlab.deploy import export
from bezlab.envs.factory import compose_config
from bezlab.nn.models import make_actor_critic
from bezlab.train import MeanBlowUp, run, train
from bezlab.training import checkpoint

SPEC = Bounded(-torch.ones(2), torch.ones(2), (2,))


def actor_with_loc(loc: float, *overrides: str):
    """A policy (std 0.12) whose first action's pre-tanh mean, before any bound, is `loc`."""
    cfg = compose_config("train", ["algo.hidden=[8]", "algo.init_std=0.12", *overrides])
    torch.manual_seed(0)
    actor, _, _ = make_actor_critic(3, SPEC, cfg.algo)
    with torch.no_grad():
        [m for m in actor.modules() if isinstance(m, torch.nn.Linear)][-1].bias[0] = loc
    return actor


def recomputed_log_prob_error(actor) -> float:
    """Mean |the collector's log-prob - the one PPO's update recomputes from the action|."""
    td = TensorDict({"observation": torch.zeros(4096, 3)}, [4096])
    with torch.no_grad(), set_exploration_type(ExplorationType.RANDOM):
        collected = actor(td)  # as the collector samples: the log-prob of the pre-tanh sample
        again = actor.get_dist(td.select("observation")).log_prob(collected["action"])  # through atanh
    return float((again - collected["action_log_prob"]).abs().mean())


def test_a_saturated_actions_log_prob_survives_the_round_trip_only_inside_the_bound():
    assert recomputed_log_prob_error(actor_with_loc(4.0, "algo.loc_bound=null")) < 1e-3
    # where the diverged kick's joints drifted, unbounded (the default bound is 5)
    assert recomputed_log_prob_error(actor_with_loc(12.0, "algo.loc_bound=null")) > 100.0
    bounded = actor_with_loc(12.0)
    assert recomputed_log_prob_error(bounded) < 0.01
    with torch.no_grad():
        loc = bounded.module[0](TensorDict({"observation": torch.zeros(1, 3)}, [1]))["loc"]
    assert 4.9 < float(loc[0, 0]) < 5.0  # 5 tanh(12 / 5) = 4.92


def test_an_unbounded_policy_loads_into_a_bounded_one_and_acts_nearly_as_before():
    plain, bounded = actor_with_loc(1.0, "algo.loc_bound=null"), actor_with_loc(0.0)
    bounded.load_state_dict(plain.state_dict())  # the same parameters: a resume may switch it on
    td = TensorDict({"observation": torch.zeros(1, 3)}, [1])
    with torch.no_grad(), set_exploration_type(ExplorationType.DETERMINISTIC):
        before, after = plain(td.clone())["action"], bounded(td.clone())["action"]
    assert 0.0 < float((before - after).abs().max()) < 0.01  # tanh(1) against tanh(5 tanh(0.2))


def test_the_export_applies_the_bound_as_the_policy_does():
    loc = torch.linspace(-20.0, 20.0, 18 * 41).reshape(41, 18)
    dist = TanhNormal(5.0 * torch.tanh(loc / 5.0), torch.ones_like(loc))
    policy = export.DeployedPolicy(torch.nn.Identity(), torch.nn.Identity(), -1.0, 1.0, torch.zeros(18), 1.0, [],
                                   torch.full((18,), -9.0), torch.full((18,), 9.0), loc_bound=5.0)
    _, action = policy(loc)
    assert torch.equal(action, dist.deterministic_sample.clamp(-1.0, 1.0))


def test_training_with_a_loc_bound_keeps_every_collected_mean_inside_it(tmp_path):
    cheap = ["num_envs=8", "algo.horizon=8", "algo.minibatch=64", "algo.hidden=[16,16]", "task.episode_length_s=0.5",
             "eval.episodes=0", "record.steps=0", "frames=256", "algo.init_action_gain=30.0", "algo.loc_bound=0.3"]
    train(compose_config("train", cheap), tmp_path / "run")
    rows = (tmp_path / "run" / "train" / "scalars" / "policy" / "loc_max.csv").read_text().split()
    peaks = [float(r.split(",")[1]) for r in rows]
    assert len(peaks) == 4 and 0.25 < max(peaks) <= 0.3 + 1e-6, peaks  # pressed against the bound, never past it


BLOWN = ["num_envs=8", "algo.horizon=8", "algo.minibatch=64", "algo.hidden=[16,16]", "task.episode_length_s=0.5",
         "eval.episodes=0", "record.steps=0", "algo.init_action_gain=30.0", "algo.loc_bound=null"]  # |loc| ~23 at once


def test_an_unbounded_mean_that_blows_up_stops_the_job_where_the_fallback_is_off(tmp_path):
    overrides = [*BLOWN, "frames=256", "algo.loc_bound_fallback=null"]
    with pytest.raises(MeanBlowUp, match=r"non-finite .* at iteration 1: .*no checkpoint was written yet.*"
                                         r"pre-tanh action mean reached 2\d\.\d.*algo.loc_bound=5"):
        run(compose_config("train", overrides), tmp_path / "run", overrides)


def test_an_unbounded_mean_that_blows_up_at_the_start_trains_again_bounded(tmp_path, capsys):
    overrides, job = [*BLOWN, "frames=256"], tmp_path / "run"
    run(compose_config("train", overrides), job, overrides)
    assert "reached 2" in capsys.readouterr().out  # the warning names the mean that blew up
    saved = checkpoint.load(job)
    assert saved["final"] and saved["frames"] == 256 and saved["config"]["algo"]["loc_bound"] == 5
    assert saved["overrides"] == [*overrides, "algo.loc_bound=5"] and saved["launched"] == overrides
    steps = [r.split(",")[0] for r in (job / "train" / "scalars" / "kl.csv").read_text().split()]
    assert steps == ["64", "128", "192", "256"]  # the blown try's rows are gone


def test_a_run_from_python_that_blows_up_at_the_start_saves_its_bound_in_its_config(tmp_path):
    """No command line to add the bound to: the saved config holds it, which a resume reads."""
    job = tmp_path / "run"
    run(compose_config("train", [*BLOWN, "frames=128"]), job, None)
    saved = checkpoint.load(job)
    assert saved["overrides"] is None and saved["config"]["algo"]["loc_bound"] == 5
    assert saved["config"]["algo"]["init_action_gain"] == 30.0 and saved["frames"] == 128


def test_an_unbounded_mean_that_blows_up_later_goes_on_bounded_from_the_last_checkpoint(tmp_path, capsys):
    job = tmp_path / "run"
    first = [*BLOWN, "frames=64", "algo.loc_bound=5"]  # bounded: a checkpoint whose unbounded mean is ~23
    run(compose_config("train", first), job, first)
    again = [*BLOWN, "frames=256", f"resume={job}"]  # go on unbounded: the first update blows up
    run(compose_config("train", again), job, again)
    assert "going on with algo.loc_bound=5 (algo.loc_bound_fallback) from the last checkpoint" in capsys.readouterr().out
    saved = checkpoint.load(job)
    assert saved["final"] and saved["frames"] == 256 and saved["config"]["algo"]["loc_bound"] == 5
    assert "algo.loc_bound=5" in saved["overrides"]  # a later resume keeps the bound
    assert saved["launched"] == first  # a sweep still knows the job by its first command line
