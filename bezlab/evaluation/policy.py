"""Load a trained policy and the env it was trained on from a checkpoint."""

from __future__ import annotations

from collections.abc import Sequence

from omegaconf import DictConfig, OmegaConf

from bezlab.envs.factory import env_from_config
from bezlab.nn.models import make_actor_critic, recurrent_env
from bezlab.schema import check_train, merge_dotted
from bezlab.training import checkpoint


ENV_GROUPS = ("robot", "sim", "randomization")  # config groups an evaluation may swap whole


def checkpoint_config(ckpt: dict, num_envs: int, overrides: Sequence[str] = ()) -> DictConfig:
    """The run's config with `num_envs` robots and dotted overrides (e.g. task.params.goal_mode=random),
    checked like a training config: an unknown key or a bad value is a ValueError naming it.
    Evaluations run on MuJoCo's C engine whatever backend trained (`sim.backend` is not physics:
    the same model; a few robots are fastest there); an override `sim.backend=warp` keeps warp.
    They run without the run's domain randomisation unless an override names it
    (evaluate_without_randomization)."""
    cfg = OmegaConf.create(ckpt["config"])
    cfg.num_envs = num_envs
    cfg.sim.backend = "c"
    groups = [o for o in overrides if o.split("=", 1)[0] in ENV_GROUPS]
    # the training randomisation stays on only where an override asks for it (randomization=<name>
    # or randomization.<key>=...)
    names_randomization = any(o.lstrip("+~").split("=", 1)[0].split(".")[0] == "randomization" for o in overrides)
    overrides = [o for o in overrides if o not in groups]
    for o in groups:  # a whole group from conf/, e.g. robot=thesis_pd
        from bezlab.envs.factory import available, compose_config

        group, name = o.split("=", 1)
        if name not in available(group):
            raise ValueError(f"unknown {group} profile {name!r}; available: {available(group)}")
        cfg[group] = compose_config("env", [o])[group]
    if not names_randomization:
        evaluate_without_randomization(cfg)
    merge_dotted(cfg, overrides, "the checkpoint's config")  # a typo is an error, +key adds one
    check_train(cfg)
    return cfg


def evaluate_without_randomization(cfg: DictConfig) -> None:
    """Turn the run's domain randomisation off: an evaluation measures the model itself (or the
    held-out profile asked for), not a fresh draw of the training ranges on top of it (a profile
    such as physics=soft_contacts would be scaled again by each draw). The critic's privileged
    `physics` term reads the draws; the critic is not evaluated, so it is dropped with them. A
    diagnostic policy that observes them itself (an oracle, `task.observations.physics`) keeps the
    draws on with every robot on the nominal physics (`nominal_share` 1): it reads the nominal
    factors, and a held-out profile is then one it cannot see, as a deployed robot."""
    oracle = "physics" in (cfg.task.get("observations") or {})
    if cfg.get("randomization") is not None:
        cfg.randomization.enabled = oracle and bool(cfg.randomization.get("enabled", False))
        if cfg.randomization.enabled:
            cfg.randomization.nominal_share = 1.0
    critic = cfg.task.get("critic_observations")
    if critic is not None and "physics" in critic:
        critic.pop("physics")


class _Overridden:
    """An env whose `set_param` leaves alone the parameters an evaluation set itself."""

    def __init__(self, env, kept: set[str]):
        self.env, self.kept = env, kept

    def set_param(self, path: str, value) -> None:
        # evaluated without the randomisation, a schedule of its ranges has nothing to move
        off = path.startswith("randomization.") and not self.env.randomizer.cfg
        if path not in self.kept and not off:
            self.env.set_param(path, value)


def apply_curriculum(env, cfg, ckpt: dict, overrides: Sequence[str] = ()) -> None:
    """Put the env in the curriculum state the checkpoint was saved in (a scheduled
    task.action_scale at the saved frames, the stages up to the saved one): the policy acts as it
    was trained last. A parameter named in `overrides` keeps the override's value."""
    from bezlab.curricula import Curriculum

    kept = {o.split("=", 1)[0].lstrip("+~") for o in overrides}
    cur = Curriculum(cfg.get("curriculum"), _Overridden(env, kept))
    if "curriculum" in ckpt:
        cur.load_state_dict(ckpt["curriculum"])
    cur.apply_schedules(int(ckpt.get("frames", 0)))


def load_policy(path: str, num_envs: int, overrides: Sequence[str] = (), seed: int = 0):
    """(env, actor, cfg) from a checkpoint: the actor includes its observation normalisation; the
    env is in the checkpoint's curriculum state (apply_curriculum)."""
    ckpt = checkpoint.load(path)
    cfg = checkpoint_config(ckpt, num_envs, overrides)
    env = env_from_config(cfg, seed=seed)
    apply_curriculum(env, cfg, ckpt, overrides)
    if env.obs_dim != ckpt["obs_dim"]:
        raise ValueError(f"the checkpoint's policy reads {ckpt['obs_dim']} observations but this env "
                         f"gives {env.obs_dim}: the overrides changed task.observations")
    actor, _, _ = make_actor_critic(env.obs_dim, env.action_spec, cfg.algo)
    actor.load_state_dict(ckpt["actor"])
    actor.eval()
    return recurrent_env(env, actor), actor, cfg


def profile_of(cfg) -> str:
    """The physics profile a config runs, e.g. "robot=bez sim=default" or "robot=thesis_pd
    sim=thesis" (and "randomization=<name>" when its draws are on); a group whose values match none
    of its configs is shown as <closest>+changes."""
    from bezlab.envs.factory import available, compose_config

    parts = []
    randomized = bool(cfg.get("randomization") is not None and cfg.randomization.get("enabled", False))
    for group in ("robot", "sim", "randomization") if randomized else ("robot", "sim"):
        mine = OmegaConf.to_container(cfg[group], resolve=True)
        best, fewest = None, None
        for name in available(group):
            ref = OmegaConf.to_container(compose_config("env", [f"{group}={name}"])[group], resolve=True)
            diff = _differences(mine, ref)
            if fewest is None or diff < fewest:
                best, fewest = name, diff
        parts.append(f"{group}={best}" + ("" if fewest == 0 else "+changes"))
    return " ".join(parts)


NOT_PHYSICS = {"nthread", "backend"}  # settings that change the speed of a run (or where it runs), not its physics


def _differences(a, b) -> int:
    if isinstance(a, dict) and isinstance(b, dict):
        return sum(_differences(a.get(k), b.get(k)) for k in a.keys() | b.keys() if k not in NOT_PHYSICS)
    return int(a != b)
