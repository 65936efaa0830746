"""Held-out physics profiles change the physics they name."""

import pytest
import torch
from omegaconf import OmegaConf

import bezlab
from bezlab.envs.factory import compose_config
from bezlab.evaluation.transfer import gap_table, physics_overrides


def env_with(profile):
    return bezlab.make_env("walk", 1, physics_overrides(profile) if profile else [], seed=0)


def test_profiles_change_what_they_name():
    base = env_with(None).sim.model
    fine = env_with("fine_timestep_cg").sim.model
    assert fine.opt.timestep == pytest.approx(base.opt.timestep / 2) and fine.opt.solver != base.opt.solver
    soft, hard = env_with("soft_contacts").sim.model, env_with("hard_contacts").sim.model
    assert (soft.geom_solref[:, 0] > base.geom_solref[:, 0]).all() and (base.geom_solref[:, 0] > hard.geom_solref[:, 0]).all()
    assert hard.opt.cone != base.opt.cone
    slippery = env_with("low_friction").sim.model
    assert slippery.geom_friction[0, 0] == pytest.approx(0.5 * base.geom_friction[0, 0])
    tired = env_with("strict_servo").sim.model
    assert (abs(tired.actuator_forcerange[:, 1]) < abs(base.actuator_forcerange[:, 1])).all()
    assert (tired.actuator_gainprm[:, 0] < base.actuator_gainprm[:, 0]).all()


def test_unknown_profile_and_gap_table():
    with pytest.raises(ValueError, match="unknown physics profile 'moon'; available: \\["):
        physics_overrides("moon")
    table = gap_table({"v": 0.5, "fell_of_10": 1}, {"v": 0.3, "fell_of_10": 4}, "low_friction")
    assert "| v | 0.500 | 0.300 | -0.200 |" in table and "| fell_of_10 | 1 | 4 | 3 |" in table


def test_physics_profiles_are_a_hydra_group_to_train_in():
    from bezlab.envs.factory import compose_config, env_from_config
    from bezlab.evaluation.transfer import held_out_profiles

    assert "none" not in held_out_profiles() and "low_friction" in held_out_profiles()
    assert compose_config("train").sim.floor_friction == 1.0  # physics: none changes nothing
    cfg = compose_config("train", ["physics=low_friction", "num_envs=2"])
    env = env_from_config(cfg)
    assert cfg.sim.floor_friction == 0.5 and "physics" not in cfg  # merged into sim, not a key
    assert float(env.sim.model.geom_friction[0, 0]) == 0.5


def test_contact_depth_script_finds_soft_ground_deeper_and_hard_ground_shallower():
    import subprocess
    import sys
    from pathlib import Path

    script = Path(__file__).resolve().parents[1] / "experiments" / "results" / "contact_depth.py"
    out = subprocess.run([sys.executable, str(script), "--physics", "none", "soft_contacts", "hard_contacts",
                          "--seconds", "1"], capture_output=True, text=True, timeout=300, check=True).stdout
    rows = [line.split("|")[1:-1] for line in out.splitlines() if line.startswith("| robot=")]
    depth = {(p.strip(), physics.strip()): float(mean) for p, physics, _, _, mean, _ in rows}
    assert len(depth) == 6
    for profile in ("robot=bez sim=default", "robot=thesis_pd sim=thesis"):
        none, soft, hard = (depth[profile, k] for k in ("none", "soft_contacts", "hard_contacts"))
        assert soft > 2 * none > 0 and hard < none  # 1.1 / 0.3 / 0.1 mm measured


def _steps(env, actor, n=40):
    """The observations over n control steps of the deterministic policy (TorchRL's rollout)."""
    from torchrl.envs.utils import ExplorationType, set_exploration_type

    with set_exploration_type(ExplorationType.DETERMINISTIC), torch.no_grad():
        return env.rollout(n, actor, break_when_any_done=False)["next", "observation"]


def test_evaluation_runs_without_the_training_randomisation_unless_asked(tmp_path):
    """A run trained on randomization=soft_ground is evaluated on the nominal model: its
    trajectory is the unrandomised run's, step for step (a held-out profile would otherwise be
    scaled again by each draw); an override naming the randomisation turns it back on."""
    from bezlab import policies
    from bezlab.evaluation.policy import checkpoint_config, load_policy, profile_of
    from bezlab.training import checkpoint

    ckpt = checkpoint.load(str(policies.path("kick")))
    ckpt["config"]["randomization"] = {"enabled": True, "contact_time": {"dist": "uniform", "low": 2.0, "high": 3.0}}
    ckpt["config"]["task"]["critic_observations"] = {"physics": {}}  # reads the draws: dropped with them
    randomized = checkpoint.save_atomic(ckpt, tmp_path / "checkpoint.pt")
    cfg = checkpoint_config(ckpt, 2)
    assert not cfg.randomization.enabled and "physics" not in cfg.task.critic_observations
    assert profile_of(cfg) == "robot=bez sim=default"
    nominal = _steps(*load_policy(str(policies.path("kick")), 2, seed=3)[:2])
    assert torch.equal(_steps(*load_policy(str(randomized), 2, seed=3)[:2]), nominal)
    on = ["randomization.enabled=true"]
    assert "randomization=" in profile_of(checkpoint_config(ckpt, 2, on))
    assert not torch.allclose(_steps(*load_policy(str(randomized), 2, on, seed=3)[:2]), nominal, atol=1e-4)


def test_an_oracle_policy_is_evaluated_on_the_nominal_physics_that_it_reads():
    """A diagnostic policy with the drawn physics in its own observation (the *_oracle recipes)
    cannot run with the draws off (the term has nothing to read): the evaluation keeps them on with
    every robot on the nominal physics, so the policy's physics term reads factors of 1."""
    from bezlab.envs.factory import env_from_config
    from bezlab.envs.terms import OBSERVATIONS
    from bezlab.evaluation.policy import checkpoint_config

    ckpt = {"config": OmegaConf.to_container(compose_config("train", ["randomization=ground", "+task.observations.physics={}"]))}
    cfg = checkpoint_config(ckpt, 3)
    assert cfg.randomization.enabled and cfg.randomization.nominal_share == 1.0
    env = env_from_config(cfg, seed=0)
    env.reset()
    factors = OBSERVATIONS["physics"](env.state)  # what the oracle policy observes
    assert factors.shape == (3, 2) and torch.equal(factors, torch.ones_like(factors))
    plain = checkpoint_config({"config": OmegaConf.to_container(compose_config("train", ["randomization=ground"]))}, 3)
    assert not plain.randomization.enabled  # a policy that does not read the draws runs without them


def test_start_profile_sees_the_shipped_thesis_walk_get_going_and_a_standing_robot_stay():
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "experiments" / "results"))
    from start_profile import start_profile
    from servo_load import load_straight

    env, actor, _ = load_straight("walk_thesis_pd", 4, 7, ["task.params.distance=100.0"])
    means, t2, n2 = start_profile(env, actor, 2.5, 0.25)
    assert means[0] < 0.5 and min(means[-3:]) > 1.0  # from standstill to over 1 m/s
    assert n2 == 4 and 1.6 < t2 < 2.4  # 2 m in about 1.9 s: bezlab-eval's 1.03 m/s over 2 m

    def stand(td):
        return td.set("action", torch.zeros(td.batch_size[0], 18))

    means, t2, n2 = start_profile(env, stand, 1.0, 0.25)
    assert t2 is None and n2 == 0 and max(abs(m) for m in means) < 0.1
