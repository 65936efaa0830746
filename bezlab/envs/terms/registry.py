"""Named terms looked up by their config key: small functions `(state, **params) -> tensor [N]`,
or, for a term that keeps state between steps (e.g. how long each foot has been in the air),
a class built with the params, called with the state, and told which robots were reset:

    @reward
    class feet_air_time:
        def __init__(self, threshold: float = 0.25): ...
        def __call__(self, s: BezState) -> torch.Tensor: ...   # [N]
        def reset(self, ids: torch.Tensor) -> None: ...        # robots `ids` start a new episode
"""

from __future__ import annotations

import inspect
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass


def config_number(value, field: str, kind: type = float):
    """`value` as a finite `kind` (float or int), else a ValueError naming the config `field`.
    The one conversion for every number the env reads from its config, so that a typo
    (`task.rewards.upright.weight=big`) names its key instead of failing in float()."""
    try:
        if isinstance(value, (bool, type(None))):  # float(True) would pass silently
            raise TypeError
        number = kind(value)
        ok = math.isfinite(number) and (kind is float or number == float(value))  # int(2.5) truncates
    except (TypeError, ValueError, OverflowError):
        ok = False
    if not ok:
        what = "a number" if kind is float else "an integer"
        raise ValueError(f"{field} must be {what}, got {value!r}")
    return number


class Registry(dict):
    """A name -> function table; `@registry.register` adds a function under its own name. A
    term's params are the arguments after its first (the state); with `keyword_only`, those
    after `*` (events, whose leading arguments differ by mode)."""

    def __init__(self, kind: str, keyword_only: bool = False):
        super().__init__()
        self.kind, self.keyword_only = kind, keyword_only

    def register(self, fn: Callable) -> Callable:
        """Add a term function, or a term class (built with its params, `reset(ids)` optional)."""
        if fn.__name__ in self:
            raise ValueError(f"{self.kind} term {fn.__name__!r} is registered twice")
        self[fn.__name__] = fn
        return fn

    def bind(self, name: str, params: Mapping, field: str) -> "Term":
        """The term `name` with its params checked against the function's signature."""
        if name not in self:
            raise ValueError(f"unknown {self.kind} term {field}.{name}; available: {sorted(self)}")
        fn = self[name]
        stateful = inspect.isclass(fn)
        target = fn.__init__ if stateful else fn  # a class takes its params when it is built
        signature = inspect.signature(target)
        by_keyword = self.keyword_only and not stateful
        accepted = ([n for n, p in signature.parameters.items() if p.kind is p.KEYWORD_ONLY] if by_keyword
                    else list(signature.parameters)[1:])
        unknown = set(params) - set(accepted)
        if unknown:
            raise ValueError(f"{field}.{name} has unknown parameters {sorted(unknown)}; "
                             f"{name} takes {accepted}")
        try:
            if by_keyword:
                missing = [n for n in accepted if signature.parameters[n].default is inspect.Parameter.empty
                           and n not in params]
                if missing:
                    raise TypeError(f"missing a required argument: {missing[0]!r}")
            else:
                signature.bind(None, **params)
        except TypeError as err:
            raise ValueError(f"{field}.{name}: {err}; {name} takes {accepted}") from None
        params = dict(params)
        for key, value in params.items():  # a float parameter must be one (None where allowed)
            annotation = str(signature.parameters[key].annotation)  # a string: postponed annotations
            if annotation.startswith("float") and not (value is None and "None" in annotation):
                params[key] = config_number(value, f"{field}.{name}.{key}")
        defaults = {n: p.default for n, p in signature.parameters.items()
                    if n in accepted and p.default is not inspect.Parameter.empty}
        settings = {**defaults, **params}  # every param the term runs with, its defaults included
        return Term(name, fn(**params), {}, settings) if stateful else Term(name, fn, params, settings)


@dataclass
class Term:
    name: str
    fn: Callable
    params: dict  # passed at each call (a class term took its own when it was built)
    settings: dict | None = None  # the params as configured, for both kinds (e.g. an export's metadata)

    def __call__(self, state):
        return self.fn(state, **self.params)

    def reset(self, ids) -> None:
        """Tell a stateful term that robots `ids` start a new episode (a plain function keeps none)."""
        reset = getattr(self.fn, "reset", None)
        if reset is not None:
            reset(ids)
