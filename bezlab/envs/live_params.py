"""Parameters a running BezEnv can change (curricula and schedules write them between batches).

A path names one number in the config the env was built from: `task.params.<key>`,
`task.rewards.<term>.weight` or `.<param>`, `task.terminations.<term>.<param>`,
`task.action_scale`, `randomization.<entry>.<low|high|mean|std>` (or `.nominal_share`). A path
the env cannot change is an error naming the ones it can.
"""

from __future__ import annotations

from bezlab.envs.terms import REWARDS, TERMINATIONS
from bezlab.envs.terms.registry import config_number


def set_param(env, path: str, value) -> None:
    """Set `path` (see the module docstring) on `env` to `value`; takes effect at the next step or reset."""
    parts = path.split(".")
    if parts[:2] == ["task", "params"] and len(parts) == 3:
        if parts[2] not in env.task.params:
            raise ValueError(f"{path}: task {type(env.task).__name__} has params {list(env.task.params)}")
        env.task.set_param(parts[2], value)
    elif parts[:2] in (["task", "rewards"], ["task", "terminations"]) and len(parts) == 4:
        terms = env.reward_terms if parts[1] == "rewards" else env.term_terms
        names = [t.name for t in terms]
        if parts[2] not in names:
            raise ValueError(f"{path}: only terms active from the start can change (a zero-weight term is "
                             f"left out unless task.keep_rewards names it; bezlab-train adds the terms its "
                             f"curriculum sets); active: {names}")
        i = names.index(parts[2])
        if parts[3] == "weight" and parts[1] == "rewards":
            env.set_reward_weight(i, config_number(value, path))
        else:
            registry = REWARDS if parts[1] == "rewards" else TERMINATIONS
            if parts[3] == "time_out":
                raise ValueError(f"{path}: whether a termination is a time-out is fixed when the env is built")
            terms[i] = registry.bind(parts[2], {**terms[i].params, parts[3]: value}, f"task.{parts[1]}")
    elif path == "task.action_scale":
        env.action_scale = config_number(value, path)
    elif parts[0] == "randomization" and len(parts) > 1:
        env.randomizer.set(".".join(parts[1:]), config_number(value, path))
    else:
        raise ValueError(f"cannot set {path!r}: use task.params.<key>, task.rewards.<term>.<weight|param>, "
                         "task.terminations.<term>.<param>, task.action_scale or randomization.<entry>.<bound>")
